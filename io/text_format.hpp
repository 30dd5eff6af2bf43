#pragma once
// printf's fixed-width number fields for the text reports, through std::to_chars: the same
// characters ("%*.*f", "%*.*g", "%*zu", "%*s", left-aligned with '-') at a fraction of
// printf's cost (a report line is a dozen fields). std::to_chars with a precision is
// specified as printf in the "C" locale: both round the exact binary value to the nearest
// decimal, ties to even. Checked against std::snprintf in tests/io/text_format_test.cpp.

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>

namespace stillpoint {

enum class Align { right, left };

inline void append_padded(std::string& out, std::string_view s, int width, Align align) {
  const std::size_t pad =
      s.size() < static_cast<std::size_t>(width) ? static_cast<std::size_t>(width) - s.size() : 0;
  if (align == Align::right) {
    out.append(pad, ' ');
  }
  out.append(s);
  if (align == Align::left) {
    out.append(pad, ' ');
  }
}

// "%*.*f" (chars_format::fixed) or "%*.*g" (chars_format::general) of v.
inline void append_double(std::string& out, double v, std::chars_format format, int precision,
                          int width, Align align = Align::right) {
  char buf[352];  // the longest fixed double (309 digits) with a sign, point and 32 decimals
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, format, precision);
  const std::string_view s =
      r.ec == std::errc() ? std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)) : "?";
  append_padded(out, s, width, align);
}

// "%*zu" of n.
inline void append_size(std::string& out, std::size_t n, int width, Align align = Align::right) {
  char buf[24];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, n);
  append_padded(out, std::string_view(buf, static_cast<std::size_t>(r.ptr - buf)), width, align);
}

}  // namespace stillpoint
