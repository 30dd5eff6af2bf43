#pragma once
// The whole contents of a take file.

#include <cstddef>
#include <limits>
#include <string>

namespace stillpoint {

// The bytes of the file at `path`. Throws InputError naming the path when it is a directory
// (`expected` says what was expected instead, e.g. "a BVH file"), cannot be opened or cannot
// be read whole. At most `max_bytes` are read: the first ones.
std::string file_bytes(const std::string& path, const std::string& expected,
                       std::size_t max_bytes = std::numeric_limits<std::size_t>::max());

}  // namespace stillpoint
