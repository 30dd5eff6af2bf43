#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>

#include "io/c3d_file.hpp"
#include "io/c3d_parameters.hpp"
#include "io/coordinate_limit.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"

namespace stillpoint {
namespace {

constexpr std::size_t kBlock = 512;

// Where a file's frames are and how their words are written: floating-point (scale < 0,
// positions in the file's units) or integers (times the scale); per frame, for each point x,
// y, z and a residual word, then the frame's analog words.
struct DataLayout {
  std::size_t start = 0;  // byte offset of the first frame
  bool real = true;
  double scale = 1.0;
  std::size_t word = 4;  // bytes per word
  std::size_t points = 0;
  std::size_t analog_words = 0;

  std::size_t frame_bytes() const { return (4 * points + analog_words) * word; }
  std::size_t frame_at(std::size_t f) const { return start + f * frame_bytes(); }
  std::size_t analog_at(std::size_t f) const { return frame_at(f) + 4 * points * word; }
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& path, bool rate_given)
      : b_(bytes), path_(path), rate_given_(rate_given), w_{bytes, C3dProcessor::intel} {}

  C3dFile parse() {
    C3dFile out;
    out.path = path_;
    need(0, kBlock, "a 512-byte header");
    const std::size_t param_block = u8(0);
    if (u8(1) != 0x50) {
      fail(1, "the C3D key 0x50 in the header's second byte, found " + std::to_string(u8(1)));
    }
    if (param_block == 0) {
      fail(0, "a parameter section block number of at least 1");
    }
    const std::size_t params = (param_block - 1) * kBlock;
    need(params, 4, "the parameter section's 4-byte header");
    const int proc = u8(params + 3);
    if (proc < 84 || proc > 86) {
      fail(params + 3,
           "a processor type of 84 (Intel), 85 (DEC) or 86 (MIPS), found " + std::to_string(proc));
    }
    w_.processor = proc == 84   ? C3dProcessor::intel
                   : proc == 85 ? C3dProcessor::dec
                                : C3dProcessor::mips;
    params_.emplace(w_, params + 4, path_);

    std::size_t points = u16(2);
    if (const auto used = integer("POINT", "USED")) {
      points = *used;
    }
    const std::size_t analog_words = u16(4);
    const std::size_t first = u16(6);
    const std::size_t last = u16(8);
    double scale = f32(12);
    if (const auto s = real("POINT", "SCALE")) {
      scale = *s;
    }
    std::size_t data_start = u16(16);
    if (const auto d = integer("POINT", "DATA_START")) {
      data_start = *d;
    }
    double rate = f32(20);
    if (!(rate > 0.0) || !std::isfinite(rate)) {
      rate = real("POINT", "RATE").value_or(0.0);
    }
    // A rate of 0 is an exporter's "unknown": read when the caller times the frames.
    if (!(rate > 0.0 || (rate_given_ && rate == 0.0)) || !std::isfinite(rate) || rate > 1e6) {
      fail(20, std::string("a positive frame rate in the header or POINT:RATE") +
                   (rate == 0.0 ? " (--fps gives the rate)" : ""));
    }
    if (last < first) {
      fail(8, "a last frame (" + std::to_string(last) + ") not before the first (" +
                  std::to_string(first) + ")");
    }
    std::size_t frames = last - first + 1;
    if (const auto f = integer("POINT", "FRAMES"); f && *f > frames) {
      frames = *f;  // the header's 16-bit frame numbers cap at 65 535
    }
    if (data_start == 0) {
      fail(16, "a data section block number of at least 1");
    }
    out.first_frame = first;
    out.frames = frames;
    out.rate = rate;
    out.units = c3d_trimmed(text("POINT", "UNITS").value_or("mm"));
    if (out.units.empty()) {
      out.units = "mm";
    }
    const std::string screen = c3d_trimmed(text("POINT", "Y_SCREEN").value_or(""));
    const int axis = screen.size() == 2 ? std::toupper(static_cast<unsigned char>(screen[1])) : 0;
    if (axis >= 'X' && axis <= 'Z' && (screen[0] == '+' || screen[0] == '-')) {
      out.up[static_cast<std::size_t>(axis - 'X')] = screen[0] == '+' ? 1.0 : -1.0;
    }
    out.labels = labels(points);
    for (const char* group :
         {"ANGLES", "FORCES", "MOMENTS", "POWERS", "SCALARS", "MODELED_MARKERS"}) {
      for (const std::string& l : strings("POINT", group)) {
        out.derived.push_back(l);
      }
    }
    DataLayout data;
    data.start = (data_start - 1) * kBlock;
    data.real = scale < 0.0;
    data.scale = scale;
    data.word = data.real ? 4 : 2;
    data.points = points;
    data.analog_words = analog_words;
    read_points(out, data);
    read_plates(out, data);
    read_events(out);
    return out;
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& expected) const {
    fail_c3d(path_, at, expected);
  }

  void need(std::size_t at, std::size_t n, const std::string& what) const {
    if (at > b_.size() || n > b_.size() - at) {
      fail(at, what + ", found the end of the file (" + std::to_string(b_.size()) + " bytes)");
    }
  }

  int u8(std::size_t at) const { return w_.u8(at); }
  std::uint16_t u16(std::size_t at) const { return w_.u16(at); }
  std::int16_t i16(std::size_t at) const { return w_.i16(at); }
  double f32(std::size_t at) const { return w_.f32(at); }

  const C3dParameterEntry* find(const std::string& group, const std::string& name) const {
    return params_->find(group, name);
  }

  std::optional<std::size_t> integer(const std::string& group, const std::string& name) const {
    const C3dParameterEntry* p = find(group, name);
    return p == nullptr ? std::nullopt : c3d_count(w_, *p);
  }

  // A scalar parameter (the first value of an int16 or float array).
  std::optional<double> real(const std::string& group, const std::string& name) const {
    const std::vector<double> v = values(group, name);
    return v.empty() ? std::nullopt : std::optional<double>(v.front());
  }

  // One word of point or analog data, as a number.
  double word(const DataLayout& data, std::size_t at) const {
    return data.real ? f32(at) : static_cast<double>(i16(at));
  }

  std::optional<std::string> text(const std::string& group, const std::string& name) const {
    const C3dParameterEntry* p = find(group, name);
    if (p == nullptr || p->type != -1) {
      return std::nullopt;
    }
    return std::string(b_.substr(p->data, p->bytes));
  }

  std::vector<std::string> strings(const std::string& group, const std::string& name) const {
    const C3dParameterEntry* p = find(group, name);
    return p == nullptr ? std::vector<std::string>{} : c3d_strings(w_, *p);
  }

  std::vector<std::string> labels(std::size_t points) const {
    std::vector<std::string> all = strings("POINT", "LABELS");
    for (int k = 2; all.size() < points && k < 1000; ++k) {
      const std::vector<std::string> more = strings("POINT", "LABELS" + std::to_string(k));
      if (more.empty()) {
        break;
      }
      all.insert(all.end(), more.begin(), more.end());
    }
    all.resize(points);
    for (std::size_t k = 0; k < points; ++k) {
      if (all[k].empty()) {
        all[k] = "point" + std::to_string(k + 1);
      }
    }
    return all;
  }

  // The points of every frame (a negative residual word: not seen on that frame).
  void read_points(C3dFile& out, const DataLayout& data) const {
    const std::size_t points = data.points;
    const std::size_t per_frame = data.frame_bytes();
    const std::size_t available = data.start < b_.size() ? b_.size() - data.start : 0;
    if (per_frame > 0 && out.frames > available / per_frame) {
      fail(data.start, std::to_string(out.frames) + " frames of " + std::to_string(per_frame) +
                           " bytes of point and analog data, found " + std::to_string(available) +
                           " bytes");
    }
    out.positions.assign(3 * out.frames * points, 0.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double scale = data.real ? 1.0 : data.scale;
    for (std::size_t f = 0; f < out.frames; ++f) {
      for (std::size_t p = 0; p < points; ++p) {
        const std::size_t q = data.frame_at(f) + 4 * p * data.word;
        double* xyz = out.positions.data() + 3 * (f * points + p);
        for (std::size_t k = 0; k < 3; ++k) {
          xyz[k] = word(data, q + k * data.word) * scale;
        }
        const double residual = word(data, q + 3 * data.word);
        // Coordinates that are no number, or beyond kMaxCoordinate, are no measurement:
        // some writers mark a lost marker so, and they would take the arithmetic out of range.
        const auto measured = [](double x) { return std::abs(x) <= kMaxCoordinate; };
        if (residual < 0.0 || !measured(xyz[0]) || !measured(xyz[1]) || !measured(xyz[2])) {
          xyz[0] = xyz[1] = xyz[2] = nan;
        }
      }
    }
  }

  std::vector<double> values(const std::string& group, const std::string& name) const {
    const C3dParameterEntry* p = find(group, name);
    return p == nullptr ? std::vector<double>{} : c3d_numbers(w_, *p);
  }

  // The labelled events (C3dFile::events).
  void read_events(C3dFile& out) const {
    const std::vector<double> times = values("EVENT", "TIMES");
    const std::vector<std::string> contexts = strings("EVENT", "CONTEXTS");
    const std::vector<std::string> labels = strings("EVENT", "LABELS");
    const std::size_t used =
        std::min(integer("EVENT", "USED").value_or(times.size() / 2), times.size() / 2);
    for (std::size_t k = 0; k < used; ++k) {
      const double t = 60.0 * times[2 * k] + times[2 * k + 1];
      if (std::isfinite(t)) {
        out.events.push_back({k < contexts.size() ? contexts[k] : std::string(),
                              k < labels.size() ? labels[k] : std::string(), t});
      }
    }
  }

  // The vertical load of each force plate (C3dFile::plate_loads). A frame's analog words
  // are, for each of its samples, one word per channel. read_points has checked the frames
  // lie in the file.
  void read_plates(C3dFile& out, const DataLayout& data) const {
    const std::size_t channels = integer("ANALOG", "USED").value_or(0);
    if (channels == 0 || data.analog_words == 0 || data.analog_words % channels != 0) {
      return;
    }
    const std::size_t samples = data.analog_words / channels;
    const std::vector<double> kinds = values("FORCE_PLATFORM", "TYPE");
    const std::vector<double> table = values("FORCE_PLATFORM", "CHANNEL");
    const C3dParameterEntry* channel_param = find("FORCE_PLATFORM", "CHANNEL");
    const std::size_t rows =
        channel_param != nullptr && !channel_param->dims.empty() ? channel_param->dims[0] : 0;
    // Type 4: FORCE_PLATFORM:CAL_MATRIX, 6 x 6 per plate with the row index varying fastest,
    // maps the six scaled channels to forces and moments; Fz is its third row. Absent or
    // empty (some systems write it so): the identity, the channels as for type 2.
    const std::vector<double> calibration = values("FORCE_PLATFORM", "CAL_MATRIX");
    const std::vector<double> offsets = values("ANALOG", "OFFSET");
    const std::vector<double> scales = values("ANALOG", "SCALE");
    const double general = real("ANALOG", "GEN_SCALE").value_or(1.0);
    for (std::size_t plate = 0; plate < kinds.size(); ++plate) {
      // The channels the plate's vertical load sums, 0-based, and their weights: Fz for
      // types 1 and 2, fz1..fz4 for type 3, the six channels through the calibration for 4.
      std::vector<std::size_t> vertical;
      const int kind = static_cast<int>(kinds[plate]);
      std::vector<std::size_t> rows_used;
      std::vector<double> weights;
      if (kind == 1 || kind == 2) {
        rows_used = {2};
      } else if (kind == 3) {
        rows_used = {4, 5, 6, 7};
      } else if (kind == 4 && (calibration.empty() || calibration.size() >= 36 * (plate + 1))) {
        rows_used = {0, 1, 2, 3, 4, 5};
        for (std::size_t j = 0; j < 6; ++j) {
          weights.push_back(calibration.empty() ? (j == 2 ? 1.0 : 0.0)
                                                : calibration[36 * plate + 6 * j + 2]);
        }
      }
      weights.resize(rows_used.size(), 1.0);
      for (const std::size_t r : rows_used) {
        const std::size_t k = plate * rows + r;
        if (r < rows && k < table.size() && table[k] >= 1 &&
            table[k] <= static_cast<double>(channels)) {
          vertical.push_back(static_cast<std::size_t>(table[k]) - 1);
        }
      }
      if (vertical.empty() || vertical.size() != rows_used.size()) {
        continue;
      }
      std::vector<double> load(out.frames, 0.0);
      for (std::size_t f = 0; f < out.frames; ++f) {
        double sum = 0.0;
        for (std::size_t s = 0; s < samples; ++s) {
          double fz = 0.0;
          for (std::size_t v = 0; v < vertical.size(); ++v) {
            const std::size_t c = vertical[v];
            const double raw = word(data, data.analog_at(f) + (s * channels + c) * data.word);
            const double offset = c < offsets.size() ? offsets[c] : 0.0;
            const double channel_scale = c < scales.size() ? scales[c] : 1.0;
            fz += weights[v] * ((raw - offset) * general * channel_scale);
          }
          sum += std::abs(fz);
        }
        load[f] = std::isfinite(sum) ? sum / static_cast<double>(samples) : 0.0;
      }
      out.plate_loads.push_back(std::move(load));
      out.plate_numbers.push_back(plate + 1);
    }
  }

  std::string_view b_;
  const std::string& path_;
  bool rate_given_ = false;
  C3dWords w_;
  std::optional<C3dParameters> params_;
};

}  // namespace

C3dFile parse_c3d(std::string_view bytes, const std::string& path, bool rate_given) {
  return Reader(bytes, path, rate_given).parse();
}

C3dFile read_c3d(const std::string& path, bool rate_given) {
  return parse_c3d(file_bytes(path, "a C3D file"), path, rate_given);
}

}  // namespace stillpoint
