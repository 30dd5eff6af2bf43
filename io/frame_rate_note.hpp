#pragma once
// What the reports say of a frame rate given in place of the files' own (LoadOptions::fps).

#include <sstream>
#include <string>

#include "kernel/take.hpp"

namespace stillpoint {

// "rate given, the files say 0.0083333 s per frame" when the take's rate was given
// (Take::file_frame_time), "no rate in the AMC files: 120 fps assumed, ..." when they state none
// (Take::frame_rate_assumed), else empty.
inline std::string frame_rate_note(const Take& take) {
  if (take.frame_rate_assumed) {
    std::ostringstream s;
    s << "no rate in the AMC files: " << take.fps << " fps assumed, the CMU database's";
    return s.str();
  }
  if (!take.file_frame_time) {
    return {};
  }
  std::ostringstream s;
  s << "rate given, the files say " << *take.file_frame_time << " s per frame";
  return s.str();
}

// frame_rate_note after "; ", to close a parenthesis of the rate; empty when it is.
inline std::string frame_rate_clause(const Take& take) {
  const std::string note = frame_rate_note(take);
  return note.empty() ? note : "; " + note;
}

}  // namespace stillpoint
