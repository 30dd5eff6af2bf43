#include "io/sparse_keys_note.hpp"

namespace stillpoint {

std::vector<std::string> sparse_keys_lines(const Take& take) {
  std::vector<std::string> out;
  for (const SparseKeys& s : take.sparse_keys) {
    out.push_back(take.files[s.file] + ": " + std::to_string(s.sparse) + " of " +
                  std::to_string(s.channels) +
                  " moving channels skip frames between keys: read linearly there, as Assimp "
                  "reads FBX curves (their tangents unread); export with every frame baked to "
                  "read the motion as played");
  }
  return out;
}

nlohmann::ordered_json sparse_keys_json(const Take& take) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const SparseKeys& s : take.sparse_keys) {
    out.push_back({{"file", take.files[s.file]}, {"channels", s.channels}, {"sparse", s.sparse}});
  }
  return out;
}

}  // namespace stillpoint
