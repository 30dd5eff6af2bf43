#include "io/file_bytes.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/input_error.hpp"

namespace stillpoint {

std::string file_bytes(const std::string& path, const std::string& expected,
                       std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, 0, "is a directory, expected " + expected);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) {
    throw InputError(path, 0, "cannot read its size");
  }
  in.seekg(0, std::ios::beg);
  const std::streamoff wanted =
      static_cast<std::size_t>(size) > max_bytes ? static_cast<std::streamoff>(max_bytes) : size;
  std::string bytes(static_cast<std::size_t>(wanted), '\0');
  in.read(bytes.data(), wanted);
  if (in.gcount() != wanted) {
    throw InputError(path, 0, "cannot read the whole file");
  }
  return bytes;
}

}  // namespace stillpoint
