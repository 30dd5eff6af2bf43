#pragma once
// What the reports say of an FBX file whose channels skip frames between keys (SparseKeys,
// kernel/take.hpp): the motion there is read along straight lines between keys, not along
// the file's curves.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/take.hpp"

namespace stillpoint {

// One line per such file, in file order: "FILE: 12 of 93 moving channels skip frames between
// keys: read linearly there (...)". Empty when the take has none.
std::vector<std::string> sparse_keys_lines(const Take& take);

// [{"file", "channels" (moving), "sparse"}, ...], one per such file.
nlohmann::ordered_json sparse_keys_json(const Take& take);

}  // namespace stillpoint
