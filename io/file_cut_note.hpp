#pragma once
// What the text reports say of a file cut to its take's frames (load_take: the files of one
// take a frame or a few apart).

#include <cstddef>
#include <string>

#include "kernel/take.hpp"

namespace stillpoint {

// " (4000 frames, its first 3999 read)" for file `file` of `take` when it has more frames
// than the take (Take::file_frames), else empty.
inline std::string file_cut_note(const Take& take, std::size_t file) {
  if (file >= take.file_frames.size() || take.file_frames[file] == take.frames) {
    return {};
  }
  return " (" + std::to_string(take.file_frames[file]) + " frames, its first " +
         std::to_string(take.frames) + " read)";
}

}  // namespace stillpoint
