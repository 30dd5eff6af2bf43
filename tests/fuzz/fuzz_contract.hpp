#pragma once
// What the command-line fuzz targets share: where and how they write the file they fuzz, and
// the contract a run of the program must keep on it.

#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace stillpoint::fuzz {

// A file of this process in the temporary directory, ending in `suffix`.
inline std::string temp_file(const std::string& suffix) {
  return (std::filesystem::temp_directory_path() / ("stillpoint-fuzz-" + std::to_string(getpid())))
             .string() +
         suffix;
}

// Writes `size` bytes to `path`, replacing it; returns `path`.
inline std::string write_file(const std::string& path, const char* bytes, std::size_t size) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes, static_cast<std::streamsize>(size));
  return path;
}

// Aborts (a fault for libFuzzer) unless the run succeeded, or failed with exit code 1 and one
// line naming `path` from a reader's own checks: load_take reports an exception a reader let
// escape as "PATH: cannot be read (...)", one line naming the file for the user, but a fault
// of the reader here. (As the line's start only: a message may quote the input's bytes, and
// libFuzzer learns the strings compared and writes them into its inputs.)
// With several files (an AMC and its ASF), the line names one of them.
inline void expect_exit_contract(int rc, const std::string& err,
                                 const std::vector<std::string>& paths, const char* command) {
  const bool one_line = !err.empty() && err.find('\n') == err.size() - 1;
  bool escaped = false, named = false;
  for (const std::string& path : paths) {
    escaped = escaped || err.rfind("stillpoint: error: " + path + ": cannot be read (", 0) == 0;
    named = named || err.find(path) != std::string::npos;
  }
  if (rc == 0 || (rc == 1 && one_line && !escaped && named)) {
    return;
  }
  std::fprintf(stderr, "stillpoint %s: exit code %d, diagnostic:\n%s\n", command, rc, err.c_str());
  std::abort();
}

inline void expect_exit_contract(int rc, const std::string& err, const std::string& path,
                                 const char* command) {
  expect_exit_contract(rc, err, std::vector<std::string>{path}, command);
}

}  // namespace stillpoint::fuzz
