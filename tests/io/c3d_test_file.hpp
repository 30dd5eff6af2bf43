#pragma once
// A minimal C3D writer for tests: header, POINT parameters and point data, in Intel, DEC or
// MIPS format, floating-point or integer. Analog data is `analog_words` words per frame: the
// frame's `analog` values, or zeros; with `analog_channels`, the ANALOG group is written too,
// with `plate_type` one force plate on `plate_channels` (1-based), and with `event_times` the
// EVENT group. The data starts `spare_blocks` after the parameters.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace stillpoint::test {

struct C3dSpec {
  std::vector<std::string> labels;
  std::vector<std::vector<double>> frames;  // per frame, x y z per point; NaN: not seen
  double rate = 100.0;
  std::string units = "mm";
  int processor = 84;   // 84 Intel, 85 DEC, 86 MIPS
  double scale = -0.1;  // < 0: floating-point data; > 0: integers times scale
  unsigned analog_words = 0;
  std::vector<std::string> angles;  // POINT:ANGLES
  unsigned analog_channels = 0;
  std::vector<std::vector<double>> analog;  // per frame, analog_words raw values
  double analog_scale = 1.0;                // ANALOG:SCALE of every channel
  int analog_offset = 0;                    // ANALOG:OFFSET of every channel
  int plate_type = 0;
  std::vector<int> plate_channels;
  std::vector<double> plate_calibration;  // FORCE_PLATFORM:CAL_MATRIX (6 x 6 x 1), when given
  int first_frame = 1;                    // the header's first frame number
  // The EVENT group, when `event_times` (minutes and seconds per event) is not empty;
  // EVENT:USED is `event_used`, or the number of events when negative.
  std::vector<std::string> event_contexts;
  std::vector<std::string> event_labels;
  std::vector<double> event_times;
  int event_used = -1;
  // POINT:DATA_START written, as this type (1 byte, 2 int16, 4 float), when not 0.
  int data_start_type = 0;
  std::size_t spare_blocks = 1;  // empty blocks between the parameters and the data
};

class C3dBytes {
 public:
  explicit C3dBytes(int processor) : proc_(processor) {}
  std::string bytes;

  void u8(int v) { bytes.push_back(static_cast<char>(v & 0xff)); }
  void i16(int v) {
    const auto u = static_cast<std::uint16_t>(v);
    if (proc_ == 86) {
      u8(u >> 8);
      u8(u);
    } else {
      u8(u);
      u8(u >> 8);
    }
  }
  void f32(double v) {
    float f = static_cast<float>(proc_ == 85 ? v * 4.0 : v);
    std::uint32_t b = 0;
    std::memcpy(&b, &f, sizeof b);
    if (proc_ == 86) {
      u8(b >> 24), u8(b >> 16), u8(b >> 8), u8(b);
    } else if (proc_ == 85) {
      u8(b >> 16), u8(b >> 24), u8(b), u8(b >> 8);
    } else {
      u8(b), u8(b >> 8), u8(b >> 16), u8(b >> 24);
    }
  }
  void pad_to_block() {
    while (bytes.size() % 512 != 0) {
      u8(0);
    }
  }

 private:
  int proc_;
};

// One parameter entry of group `group` (its id): a character array of `strings` of `width`
// characters, or an int16 / float scalar.
inline void c3d_parameter(C3dBytes& b, int group, const std::string& name, int type,
                          const std::vector<int>& dims, const std::string& data) {
  b.u8(static_cast<int>(name.size()));
  b.u8(group);
  b.bytes += name;
  const int size = 2 + 1 + 1 + static_cast<int>(dims.size()) + static_cast<int>(data.size()) + 1;
  b.i16(size);
  b.u8(type);
  b.u8(static_cast<int>(dims.size()));
  for (int d : dims) {
    b.u8(d);
  }
  b.bytes += data;
  b.u8(0);  // no description
}

inline std::string c3d_file(const C3dSpec& s) {
  const std::size_t points = s.labels.size();
  const std::size_t frames = s.frames.size();
  // Parameter section first, to know where the data starts.
  C3dBytes p(s.processor);
  p.u8(1), p.u8(0x50), p.u8(0), p.u8(s.processor);
  int group_id = 0;
  const auto group = [&](const std::string& name) {
    p.u8(static_cast<int>(name.size()));
    p.u8(-(++group_id));
    p.bytes += name;
    p.i16(3);
    p.u8(0);
  };
  group("POINT");
  const auto scalar16 = [&](const std::string& name, int v) {
    C3dBytes d(s.processor);
    d.i16(v);
    c3d_parameter(p, group_id, name, 2, {}, d.bytes);
  };
  const auto array16 = [&](const std::string& name, const std::vector<int>& dims,
                           const std::vector<int>& v) {
    C3dBytes d(s.processor);
    for (const int x : v) {
      d.i16(x);
    }
    c3d_parameter(p, group_id, name, 2, dims, d.bytes);
  };
  const auto scalar32 = [&](const std::string& name, double v) {
    C3dBytes d(s.processor);
    d.f32(v);
    c3d_parameter(p, group_id, name, 4, {}, d.bytes);
  };
  const auto strings = [&](const std::string& name, const std::vector<std::string>& v) {
    std::size_t width = 1;
    for (const std::string& x : v) {
      width = std::max(width, x.size());
    }
    std::string d;
    for (const std::string& x : v) {
      d += x + std::string(width - x.size(), ' ');
    }
    c3d_parameter(p, group_id, name, -1, {static_cast<int>(width), static_cast<int>(v.size())}, d);
  };
  scalar16("USED", static_cast<int>(points));
  scalar32("SCALE", s.scale);
  scalar32("RATE", s.rate);
  strings("UNITS", {s.units});
  strings("Y_SCREEN", {"+Z"});
  strings("LABELS", s.labels);
  if (!s.angles.empty()) {
    strings("ANGLES", s.angles);
  }
  // Its value once the parameters' size is known: a placeholder of its size now.
  const std::size_t data_start_size = s.data_start_type == 4 ? 4 : s.data_start_type;
  std::size_t data_start_at = 0;
  if (s.data_start_type != 0) {
    c3d_parameter(p, group_id, "DATA_START", s.data_start_type, {},
                  std::string(data_start_size, '\0'));
    data_start_at = p.bytes.size() - 1 - data_start_size;
  }
  if (s.analog_channels > 0) {
    group("ANALOG");
    const int n = static_cast<int>(s.analog_channels);
    scalar16("USED", n);
    scalar32("GEN_SCALE", 1.0);
    array16("OFFSET", {n}, std::vector<int>(s.analog_channels, s.analog_offset));
    C3dBytes scales(s.processor);
    for (unsigned k = 0; k < s.analog_channels; ++k) {
      scales.f32(s.analog_scale);
    }
    c3d_parameter(p, group_id, "SCALE", 4, {n}, scales.bytes);
  }
  if (s.plate_type != 0) {
    group("FORCE_PLATFORM");
    scalar16("USED", 1);
    array16("TYPE", {1}, {s.plate_type});
    array16("CHANNEL", {static_cast<int>(s.plate_channels.size()), 1}, s.plate_channels);
    if (!s.plate_calibration.empty()) {
      C3dBytes d(s.processor);
      for (const double v : s.plate_calibration) {
        d.f32(v);
      }
      c3d_parameter(p, group_id, "CAL_MATRIX", 4, {6, 6, 1}, d.bytes);
    }
  }
  if (!s.event_times.empty()) {
    group("EVENT");
    const int n = static_cast<int>(s.event_times.size() / 2);
    scalar16("USED", s.event_used < 0 ? n : s.event_used);
    strings("CONTEXTS", s.event_contexts);
    strings("LABELS", s.event_labels);
    C3dBytes d(s.processor);
    for (const double v : s.event_times) {
      d.f32(v);
    }
    c3d_parameter(p, group_id, "TIMES", 4, {2, n}, d.bytes);
  }
  p.u8(0), p.u8(0);  // end of the parameters
  p.pad_to_block();
  const std::size_t param_blocks = p.bytes.size() / 512;
  p.bytes[2] = static_cast<char>(param_blocks);
  const std::size_t data_start = 2 + param_blocks + s.spare_blocks;  // 1-based block numbers
  if (s.data_start_type != 0) {
    C3dBytes v(s.processor);
    if (s.data_start_type == 1) {
      v.u8(static_cast<int>(data_start));
    } else if (s.data_start_type == 2) {
      v.i16(static_cast<int>(data_start));
    } else {
      v.f32(static_cast<double>(data_start));
    }
    p.bytes.replace(data_start_at, data_start_size, v.bytes);
  }

  C3dBytes h(s.processor);
  h.u8(2), h.u8(0x50);
  h.i16(static_cast<int>(points));
  h.i16(static_cast<int>(s.analog_words));
  h.i16(s.first_frame);
  h.i16(s.first_frame + static_cast<int>(frames) - 1);
  h.i16(0);
  h.f32(s.scale);
  h.i16(static_cast<int>(data_start));
  h.i16(0);
  h.f32(s.rate);
  h.pad_to_block();

  C3dBytes d(s.processor);
  for (std::size_t fi = 0; fi < frames; ++fi) {
    const std::vector<double>& f = s.frames[fi];
    for (std::size_t k = 0; k < points; ++k) {
      const bool seen = !std::isnan(f[3 * k]);
      for (int c = 0; c < 3; ++c) {
        const double v = seen ? f[3 * k + c] : 0.0;
        if (s.scale < 0) {
          d.f32(v);
        } else {
          d.i16(static_cast<int>(std::lround(v / s.scale)));
        }
      }
      if (s.scale < 0) {
        d.f32(seen ? 0.0 : -1.0);
      } else {
        d.i16(seen ? 0 : -1);
      }
    }
    for (unsigned a = 0; a < s.analog_words; ++a) {
      const double v = fi < s.analog.size() ? s.analog[fi][a] : 0.0;
      s.scale < 0 ? d.f32(v) : d.i16(static_cast<int>(v));
    }
  }
  std::string out = h.bytes;  // block 1; the parameters from block 2
  out += p.bytes;
  out += std::string(512 * s.spare_blocks, '\0');  // spare blocks before the data
  out += d.bytes;
  return out;
}

}  // namespace stillpoint::test
