#pragma once
// What the reports say of a frame rate given in place of the files' own (LoadOptions::fps).

#include <sstream>
#include <string>

#include "kernel/take.hpp"

namespace stillpoint {

// "rate given, the files say 0.0083333 s per frame" when the take's rate was given
// (Take::file_frame_time), else empty.
inline std::string frame_rate_note(const Take& take) {
  if (!take.file_frame_time) {
    return {};
  }
  std::ostringstream s;
  s << "rate given, the files say " << *take.file_frame_time << " s per frame";
  return s.str();
}

}  // namespace stillpoint
