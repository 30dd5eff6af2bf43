#include "io/trc_parser.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "io/coordinate_limit.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"
#include "io/text_lines.hpp"
#include "kernel/ascii.hpp"

namespace stillpoint {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
  return trim_blank(s, is_space);
}

bool starts_with_ci(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && ascii_iequals(s.substr(0, prefix.size()), prefix);
}

// The cells of a line: split at each tab when it has one (an empty cell is a cell), else at
// runs of spaces. Trimmed.
std::vector<std::string_view> cells(std::string_view line) {
  std::vector<std::string_view> out;
  if (line.find('\t') != std::string_view::npos) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t tab = line.find('\t', start);
      out.push_back(trim(line.substr(start, tab == std::string_view::npos ? tab : tab - start)));
      if (tab == std::string_view::npos) {
        break;
      }
      start = tab + 1;
    }
    while (!out.empty() && out.back().empty()) {
      out.pop_back();
    }
    return out;
  }
  return split_words(line, is_space);
}

// word_number, a leading '+' allowed.
std::optional<double> number(std::string_view cell) {
  if (cell.size() > 1 && cell[0] == '+' && cell[1] != '-' && cell[1] != '+') {
    cell.remove_prefix(1);
  }
  return word_number(cell);
}

// A frame number ("12", also "12.0"; is_frame_number); nullopt otherwise.
std::optional<double> whole_number(std::string_view cell) {
  const std::optional<double> v = number(cell);
  return v && is_frame_number(*v) ? v : std::nullopt;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& path, bool rate_given)
      : lines_(text), text_(text), path_(path), rate_given_(rate_given) {}

  C3dFile parse() {
    C3dFile out;
    out.path = path_;
    read_header(out);
    read_names(out);
    read_rows(out);
    return out;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw InputError(path_, line, message);
  }

  std::string_view line(std::size_t number, const char* expected) {
    std::string_view l;
    if (!lines_.next(l)) {
      fail(number, std::string("the file ends, expected ") + expected);
    }
    return l;
  }

  void read_header(C3dFile& out) {
    const std::string_view first = line(1, "a TRC file's first line, 'PathFileType 4 (X/Y/Z) ...'");
    if (!starts_with_ci(trim(first), "PathFileType")) {
      fail(1, "starts " + quote_bytes(trim(first), 16) +
                  ", expected a TRC file's first line, 'PathFileType 4 (X/Y/Z) ...'");
    }
    constexpr const char* kNames =
        "the header's names, 'DataRate CameraRate NumFrames NumMarkers Units ...'";
    const std::vector<std::string_view> names = cells(line(2, kNames));
    const std::vector<std::string_view> values = cells(line(3, "the header's values"));
    const auto value = [&](std::string_view key) -> std::optional<std::string_view> {
      for (std::size_t k = 0; k < names.size() && k < values.size(); ++k) {
        if (ascii_iequals(names[k], key)) {
          return values[k];
        }
      }
      return std::nullopt;
    };
    const auto required = [&](std::string_view key) {
      const std::optional<std::string_view> v = value(key);
      if (!v) {
        fail(3, "has no " + std::string(key) + " value, expected " + kNames +
                    " on line 2 and their values on line 3");
      }
      return *v;
    };
    const std::string_view rate_key = value("DataRate") ? "DataRate" : "CameraRate";
    const std::string_view rate = required(rate_key);
    const std::optional<double> r = number(rate);
    // With the rate given, the file's is only reported: 0 (unknown) is read too.
    if (!r || !(*r > 0.0 || (rate_given_ && *r == 0.0)) || !std::isfinite(*r)) {
      fail(3, std::string(rate_key) + " is " + quote_bytes(rate) +
                  ", expected a positive number of frames per second" +
                  (r && *r == 0.0 ? " (--fps gives the rate)" : ""));
    }
    out.rate = *r;
    const auto count = [&](std::string_view key, const char* what) {
      const std::string_view text = required(key);
      const std::optional<double> n = whole_number(text);
      if (!n || *n < 1.0) {
        fail(3, std::string(key) + " is " + quote_bytes(text) + ", expected a whole number of " +
                    what + ", at least 1");
      }
      return static_cast<std::size_t>(*n);
    };
    frames_ = count("NumFrames", "frames");
    markers_ = count("NumMarkers", "markers");
    out.units = std::string(required("Units"));
    // Each coordinate of a row takes a byte at least (its separator): more than a third as
    // many marker-frames as bytes is a header that no table of this file can fill.
    if (frames_ > text_.size() / 3 / markers_) {
      fail(3, "NumFrames " + std::to_string(frames_) + " of NumMarkers " +
                  std::to_string(markers_) + " are more marker-frames than the file's " +
                  std::to_string(text_.size()) +
                  " bytes can hold, expected the counts of its table");
    }
    out.frames = frames_;
  }

  void read_names(C3dFile& out) {
    constexpr const char* kExpected = "the marker names, 'Frame# Time NAME1 NAME2 ...'";
    const std::vector<std::string_view> c = cells(line(4, kExpected));
    if (c.size() < 2 || !starts_with_ci(c[0], "Frame")) {
      fail(4, std::string("starts ") + quote_bytes(c.empty() ? std::string_view() : c[0], 16) +
                  ", expected " + kExpected);
    }
    for (std::size_t k = 2; k < c.size(); ++k) {
      if (!c[k].empty()) {
        out.labels.emplace_back(c[k]);
      }
    }
    if (out.labels.size() > markers_) {
      fail(4, "names " + std::to_string(out.labels.size()) +
                  " markers, expected at most NumMarkers (" + std::to_string(markers_) + ")");
    }
    while (out.labels.size() < markers_) {
      out.labels.push_back("marker" + std::to_string(out.labels.size() + 1));
    }
  }

  void read_rows(C3dFile& out) {
    out.positions.assign(frames_ * markers_ * 3, kNan);
    std::size_t rows = 0;
    std::string_view l;
    while (lines_.next(l)) {
      const std::vector<std::string_view> c = cells(l);
      // The coordinates' line (X1 Y1 Z1 ..., the fifth) and blank lines hold no frame.
      if (c.empty() || (lines_.number() == 5 && !number(c[0]))) {
        continue;
      }
      read_row(out, c, rows);
      ++rows;
    }
    if (rows != frames_) {
      fail(lines_.number(), "the file ends after " + std::to_string(rows) +
                                " frames, expected NumFrames (" + std::to_string(frames_) + ")");
    }
  }

  void read_row(C3dFile& out, const std::vector<std::string_view>& c, std::size_t row) {
    const std::size_t at = lines_.number();
    const std::optional<double> frame = whole_number(c[0]);
    if (!frame) {
      fail(at, "Frame# is " + quote_bytes(c[0], 16) + ", expected a whole frame number");
    }
    if (row == 0) {
      out.first_frame = static_cast<std::size_t>(*frame);
    } else if (*frame != static_cast<double>(out.first_frame + row)) {
      fail(at, "Frame# is " + std::string(c[0]) + ", expected " +
                   std::to_string(out.first_frame + row) + " (one row per frame, in order)");
    }
    if (row >= frames_) {
      fail(at,
           "is a frame more than NumFrames (" + std::to_string(frames_) + "), expected the end");
    }
    if (c.size() > 1 && !c[1].empty() && !number(c[1])) {
      fail(at, "Time is " + quote_bytes(c[1], 16) + ", expected seconds");
    }
    const std::size_t coordinates = c.size() > 2 ? c.size() - 2 : 0;
    if (coordinates > 3 * markers_) {
      fail(at, "has " + std::to_string(coordinates) +
                   " coordinates, expected at most 3 per marker (" + std::to_string(3 * markers_) +
                   ")");
    }
    double* dst = out.positions.data() + row * markers_ * 3;
    for (std::size_t m = 0; 3 * m < coordinates; ++m) {
      double p[3];
      bool seen = true;
      for (std::size_t a = 0; a < 3; ++a) {
        const std::size_t k = 2 + 3 * m + a;
        const std::string_view cell = k < c.size() ? c[k] : std::string_view();
        const std::optional<double> v = number(cell);
        if (!v && !cell.empty()) {
          fail(at, out.labels[m] + "'s " + "XYZ"[a] + " is " + quote_bytes(cell, 16) +
                       ", expected a number, or an empty cell or NaN for a marker not seen");
        }
        p[a] = v ? *v : kNan;
        seen = seen && v && std::abs(*v) <= kMaxCoordinate;  // NaN fails too
      }
      if (seen) {
        dst[3 * m] = p[0];
        dst[3 * m + 1] = p[1];
        dst[3 * m + 2] = p[2];
      }
    }
  }

  TextLines lines_;
  std::string_view text_;
  const std::string& path_;
  std::size_t frames_ = 0;
  std::size_t markers_ = 0;
  bool rate_given_;
};

}  // namespace

C3dFile parse_trc(std::string_view text, const std::string& path, bool rate_given) {
  // A UTF-8 byte order mark, as Windows tools write one, is no part of the first line.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    text.remove_prefix(3);
  }
  return Parser(text, path, rate_given).parse();
}

C3dFile read_trc(const std::string& path, bool rate_given) {
  return parse_trc(file_bytes(path, "a TRC file"), path, rate_given);
}

}  // namespace stillpoint
