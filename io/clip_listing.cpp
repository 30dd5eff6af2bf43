#include "io/clip_listing.hpp"

#include <cstddef>

#include "kernel/ascii.hpp"

namespace stillpoint {

std::vector<std::size_t> clip_numbers(const std::vector<Clip>& clips) {
  std::vector<std::size_t> numbers;
  for (std::size_t k = 0; k < clips.size(); ++k) {
    numbers.push_back(k > 0 && clips[k - 1].file == clips[k].file ? numbers.back() + 1 : 1);
  }
  return numbers;
}

std::vector<std::string> clip_lines(const Take& take) {
  const std::vector<std::size_t> numbers = clip_numbers(take.clips);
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
        line += (i > k ? ", " : "") + std::to_string(numbers[i]) + " '" +
                replace_control_characters(take.clips[i].name) + "'" +
                (take.clips[i].read ? " (read)" : "");
      }
      lines.push_back(std::move(line));
    }
    k = end;
  }
  return lines;
}

nlohmann::ordered_json clips_json(const Take& take) {
  const std::vector<std::size_t> numbers = clip_numbers(take.clips);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < take.clips.size(); ++k) {
    const Clip& c = take.clips[k];
    list.push_back(
        {{"file", take.files[c.file]}, {"number", numbers[k]}, {"name", c.name}, {"read", c.read}});
  }
  return list;
}

}  // namespace stillpoint
