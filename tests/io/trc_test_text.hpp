#pragma once
// TRC text written from a C3D file's markers, as OpenSim and C3D-to-TRC converters write it,
// for tests: the markers (model outputs left out), the rate, the unit and the first frame,
// every coordinate with 17 significant digits (so it reads back to the same double).

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "io/c3d_file.hpp"

namespace stillpoint::test {

struct TrcStyle {
  bool tabs = true;  // else spaces (then a marker not seen is "NaN")
  const char* line_end = "\n";
};

inline std::string trc_text(const C3dFile& f, TrcStyle style = {}) {
  std::vector<std::size_t> markers;
  for (std::size_t p = 0; p < f.points(); ++p) {
    bool derived = false;
    for (const std::string& d : f.derived) {
      derived = derived || d == f.labels[p];
    }
    if (!derived) {
      markers.push_back(p);
    }
  }
  const std::string sep = style.tabs ? "\t" : " ";
  const std::string eol = style.line_end;
  const auto num = [](double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  std::string s = "PathFileType" + sep + "4" + sep + "(X/Y/Z)" + sep + "take.trc" + eol;
  s += "DataRate" + sep + "CameraRate" + sep + "NumFrames" + sep + "NumMarkers" + sep + "Units" +
       sep + "OrigDataRate" + sep + "OrigDataStartFrame" + sep + "OrigNumFrames" + eol;
  s += num(f.rate) + sep + num(f.rate) + sep + std::to_string(f.frames) + sep +
       std::to_string(markers.size()) + sep + f.units + sep + num(f.rate) + sep +
       std::to_string(f.first_frame) + sep + std::to_string(f.frames) + eol;
  s += "Frame#" + sep + "Time";
  for (const std::size_t p : markers) {
    s += sep + f.labels[p] + (style.tabs ? sep + sep : "");
  }
  s += eol + sep;
  for (std::size_t k = 1; k <= markers.size(); ++k) {
    const std::string n = std::to_string(k);
    s += sep + "X" + n + sep + "Y" + n + sep + "Z" + n;
  }
  s += eol + eol;
  for (std::size_t j = 0; j < f.frames; ++j) {
    s += std::to_string(f.first_frame + j) + sep + num(static_cast<double>(j) / f.rate);
    for (const std::size_t p : markers) {
      for (int a = 0; a < 3; ++a) {
        const double v = f.at(j, p)[a];
        s += sep + (std::isnan(v) ? (style.tabs ? std::string() : "NaN") : num(v));
      }
    }
    s += eol;
  }
  return s;
}

}  // namespace stillpoint::test
