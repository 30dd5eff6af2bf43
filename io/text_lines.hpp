#pragma once
// Lines and words of the text formats read by hand (TRC, ASF, AMC).

#include <cstddef>
#include <string_view>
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

}  // namespace stillpoint
