#pragma once
// The whole contents of a take file.

#include <string>

namespace stillpoint {

// The bytes of the file at `path`. Throws InputError naming the path when it is a directory
// (`expected` says what was expected instead, e.g. "a BVH file"), cannot be opened or cannot
// be read whole.
std::string file_bytes(const std::string& path, const std::string& expected);

}  // namespace stillpoint
