#pragma once
// Lines, words and numbers of the text formats read by hand (TRC, ASF, AMC).

#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

namespace stillpoint {

// The lines of a text, numbered from 1; LF, CRLF and CR alone (classic Mac OS) end a line.
class TextLines {
 public:
  explicit TextLines(std::string_view text) : text_(text) {}

  // The next line, without its end; false after the last.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) {
      return false;
    }
    const std::size_t end = text_.find_first_of("\r\n", pos_);
    line = text_.substr(pos_, end == std::string_view::npos ? end : end - pos_);
    pos_ = end == std::string_view::npos                                            ? text_.size()
           : text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n' ? end + 2
                                                                                    : end + 1;
    ++number_;
    return true;
  }

  std::size_t number() const { return number_; }  // of the last line read; 0 before the first

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// The runs of `line` between characters for which blank(c) holds, in order (none empty).
template <class Blank>
std::vector<std::string_view> split_words(std::string_view line, const Blank& blank) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) {
      ++i;
    }
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i])) {
      ++i;
    }
    if (i > start) {
      out.push_back(line.substr(start, i - start));
    }
  }
  return out;
}

// The number `word` spells in full, in std::from_chars' syntax (no leading '+'; nan and inf
// read as such); beyond double's range, an infinity of its sign; nullopt for anything else.
inline std::optional<double> word_number(std::string_view word) {
  double v = 0.0;
  const char* end = word.data() + word.size();
  const auto [p, ec] = std::from_chars(word.data(), end, v);
  if (p != end || word.empty()) {
    return std::nullopt;
  }
  if (ec == std::errc::result_out_of_range) {
    return word[0] == '-' ? -INFINITY : INFINITY;
  }
  return ec == std::errc() ? std::optional<double>(v) : std::nullopt;
}

// Frame numbers beyond this are no frame numbers (and first + rows stays exact in a double).
constexpr double kMaxFrameNumber = 1e15;

// Whether v is a frame number as files write them: whole, from 0 to kMaxFrameNumber.
inline bool is_frame_number(double v) {
  return v >= 0.0 && v <= kMaxFrameNumber && std::floor(v) == v;
}

}  // namespace stillpoint
