#pragma once
// The animations (clips) of a take's glTF and FBX files, as the reports list them: which were
// read and which not, so that a file of several takes (idle, walk, run) never gives one of
// them unannounced. --clip picks another (LoadOptions::clip).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/take.hpp"

namespace stillpoint {

// Per clip of `clips` (a take's, in file order), its number in its file, from 1: what
// --clip N takes.
std::vector<std::size_t> clip_numbers(const std::vector<Clip>& clips);

// One line per file with more than one clip, in file order: "1 'idle', 2 'walk' (read),
// 3 'run'", after "FILE: " when the take has several files. Empty when no file has more than
// one clip. Control characters of names are written as '?'.
std::vector<std::string> clip_lines(const Take& take);

// Every clip of the take: [{"file", "number" (1-based in its file), "name", "read"}, ...].
nlohmann::ordered_json clips_json(const Take& take);

}  // namespace stillpoint
