// libFuzzer target: a take file of any bytes through the whole command line, as the program
// reads it (`stillpoint info`, then `stillpoint detect` in text and JSON), in process.
//
// The input's first byte picks the file type (modulo 3: 0 .bvh, 1 .c3d, 2 .trc; glTF and FBX
// are read by Assimp in a helper process and are not fuzzed here), the rest is the file. The
// contract checked, beyond the sanitizers' (no crash, no undefined behaviour, no leak): the exit
// code is 0 or 1, and on 1 the diagnostic is one line naming the file, from the readers' own checks
// (not an exception they let escape). libFuzzer's -timeout and -rss_limit_mb catch hangs and giant
// allocations.
//
// Built with -DSTILLPOINT_FUZZ=ON and clang (tests/fuzz/README.md).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run.hpp"
#include "tests/fuzz/fuzz_contract.hpp"

namespace {

void run_command(const std::string& path, std::initializer_list<const char*> args) {
  std::vector<const char*> argv = {"stillpoint"};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(path.c_str());
  std::ostringstream out, err;
  const int rc = stillpoint::run(static_cast<int>(argv.size()), argv.data(), out, err);
  stillpoint::fuzz::expect_exit_contract(rc, err.str(), path, argv[1]);
}

constexpr const char* kTypes[3] = {".bvh", ".c3d", ".trc"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::string path = stillpoint::fuzz::temp_file(kTypes[data[0] % 3]);
  stillpoint::fuzz::write_file(path, reinterpret_cast<const char*>(data + 1), size - 1);
  run_command(path, {"info", "--threads", "1"});
  run_command(path, {"detect", "--threads", "1"});
  run_command(path, {"detect", "--threads", "2", "--format", "json", "--references", "all"});
  std::remove(path.c_str());
  return 0;
}
