#pragma once
// The error thrown for malformed input files. what() is one line:
// "FILE:LINE: MESSAGE", or "FILE: MESSAGE" when no single line is at fault (line == 0).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace stillpoint {

// Bytes of a file quoted in an error message: at most `most` characters (then "..."), in
// single quotes, non-printable ones as '?' (a name read from a binary file may hold any byte).
inline std::string quote_bytes(std::string_view bytes, std::size_t most = 32) {
  std::string s = "'";
  for (std::size_t i = 0; i < bytes.size() && i < most; ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    s += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (bytes.size() > most) {
    s += "...";
  }
  return s + "'";
}

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::size_t line, const std::string& message)
      : std::runtime_error(format(file, line, message)),
        file_(std::move(file)),
        line_(line),
        message_(message) {}

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }  // 1-based; 0 when not tied to one line
  const std::string& message() const { return message_; }

 private:
  // One line whatever the file's name or the message hold: line breaks and other control
  // characters become '?'.
  static std::string format(const std::string& file, std::size_t line, const std::string& msg) {
    std::string s = line > 0 ? file + ":" + std::to_string(line) + ": " + msg : file + ": " + msg;
    for (char& c : s) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        c = '?';
      }
    }
    return s;
  }

  std::string file_;
  std::size_t line_;
  std::string message_;
};

}  // namespace stillpoint
