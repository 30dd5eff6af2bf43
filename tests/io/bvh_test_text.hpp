#pragma once
// Small valid BVH texts used by the parser, loader and grouping tests. Line numbers matter to the
// tests: line 5 is the ROOT's CHANNELS, 9 the JOINT's CHANNELS, 17 'Frames:', 18 'Frame Time:', 19
// and 20 the two frames of data.

#include <string>

namespace stillpoint::test {

inline std::string small_bvh(const std::string& root = "Hips") {
  return "HIERARCHY\n"
         "ROOT " +
         root +
         "\n"
         "{\n"
         "  OFFSET 0 0 0\n"
         "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "  JOINT Knee\n"
         "  {\n"
         "    OFFSET 0 -10 0\n"
         "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n"
         "    {\n"
         "      OFFSET 0 -10 0\n"
         "    }\n"
         "  }\n"
         "}\n"
         "MOTION\n"
         "Frames: 2\n"
         "Frame Time: 0.0333333\n"
         "0 20 0 0 0 0 10 0 0\n"
         "1 20 0 0 0 0 20 0 0\n";
}

// A chain of `joints` joints (a ROOT with 6 channels, the others with 3), `frames` frames:
// frame f has the root at x = f, every other channel 0.
inline std::string chain_bvh(const std::string& root, int joints, int frames,
                             double frame_time = 1.0 / 120) {
  std::string s = "HIERARCHY\nROOT " + root +
                  "\n{\n  OFFSET 0 0 0\n"
                  "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int j = 1; j < joints; ++j) {
    s += "JOINT J" + std::to_string(j) +
         "\n{\n  OFFSET 0 5 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
  }
  s += "End Site\n{\n  OFFSET 0 5 0\n}\n";
  for (int j = 0; j < joints; ++j) {
    s += "}\n";
  }
  s += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: " + std::to_string(frame_time) +
       "\n";
  for (int f = 0; f < frames; ++f) {
    s += std::to_string(f);
    for (int k = 1; k < 6 + 3 * (joints - 1); ++k) {
      s += " 0";
    }
    s += "\n";
  }
  return s;
}

}  // namespace stillpoint::test
