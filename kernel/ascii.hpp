#pragma once
// ASCII case folding for names and file extensions (locale-independent, so deterministic).

#include <filesystem>
#include <string>

namespace stillpoint {

inline std::string ascii_lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') {
      c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return s;
}

// The extension of `path` with its dot, lower case: ".bvh" for "take.BVH"; "" for none.
inline std::string lower_extension(const std::string& path) {
  return ascii_lower(std::filesystem::path(path).extension().string());
}

}  // namespace stillpoint
