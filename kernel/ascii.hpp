#pragma once
// ASCII case folding for names and file extensions, and control characters in names
// (locale-independent, so deterministic).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace stillpoint {

inline char ascii_lower(char c) {
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

inline std::string ascii_lower(std::string s) {
  for (char& c : s) {
    c = ascii_lower(c);
  }
  return s;
}

// Whether `a` and `b` are equal but for the case of ASCII letters.
inline bool ascii_iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ascii_lower(a[i]) != ascii_lower(b[i])) {
      return false;
    }
  }
  return true;
}

// `s` without the characters at either end for which blank(c) holds.
template <class Blank>
std::string_view trim_blank(std::string_view s, const Blank& blank) {
  while (!s.empty() && blank(s.front())) {
    s.remove_prefix(1);
  }
  while (!s.empty() && blank(s.back())) {
    s.remove_suffix(1);
  }
  return s;
}

// `s` with its control characters (below 0x20, and DEL) as '?', so that a name read from a
// file stays on one line of a report; other bytes (UTF-8) are kept.
inline std::string replace_control_characters(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      c = '?';
    }
  }
  return s;
}

// The extension of `path` with its dot, lower case: ".bvh" for "take.BVH"; "" for none.
inline std::string lower_extension(const std::string& path) {
  return ascii_lower(std::filesystem::path(path).extension().string());
}

}  // namespace stillpoint
