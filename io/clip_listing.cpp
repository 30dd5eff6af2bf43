#include "io/clip_listing.hpp"

#include <cstddef>

namespace stillpoint {
namespace {

std::string printable(const std::string& name) {
  std::string s = name;
  for (char& c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      c = '?';
    }
  }
  return s;
}

}  // namespace

std::vector<std::string> clip_lines(const Take& take) {
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < take.clips.size();) {
    const std::size_t file = take.clips[k].file;
    std::size_t end = k;
    while (end < take.clips.size() && take.clips[end].file == file) {
      ++end;
    }
    if (end - k > 1) {
      std::string line = take.files.size() > 1 ? take.files[file] + ": " : std::string();
      for (std::size_t i = k; i < end; ++i) {
        line += (i > k ? ", " : "") + std::to_string(i - k + 1) + " '" +
                printable(take.clips[i].name) + "'" + (take.clips[i].read ? " (read)" : "");
      }
      lines.push_back(std::move(line));
    }
    k = end;
  }
  return lines;
}

nlohmann::ordered_json clips_json(const Take& take) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  std::size_t number = 0;
  for (std::size_t k = 0; k < take.clips.size(); ++k) {
    const Clip& c = take.clips[k];
    number = k > 0 && take.clips[k - 1].file == c.file ? number + 1 : 1;
    list.push_back(
        {{"file", take.files[c.file]}, {"number", number}, {"name", c.name}, {"read", c.read}});
  }
  return list;
}

}  // namespace stillpoint
