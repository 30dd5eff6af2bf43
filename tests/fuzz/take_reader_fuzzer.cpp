// libFuzzer target: a take file of any bytes through the whole command line, as the program
// reads it (`stillpoint info`, then `stillpoint detect` in text and JSON), in process.
//
// The input's first byte picks the file type (modulo 4: 0 .bvh, 1 .c3d, 2 .trc, 3 an ASF
// skeleton and an AMC motion, the rest split at its first NUL byte; glTF and FBX are read by
// Assimp in a helper process and are not fuzzed here), and its next bit whether `info` gives
// the rate (`--fps 50`, under which a file's own rate need not be one), the rest is the file. The
// contract checked, beyond the sanitizers' (no crash, no undefined behaviour, no leak): the exit
// code is 0 or 1, and on 1 the diagnostic is one line naming the file, from the readers' own checks
// (not an exception they let escape). A C3D file is also written with the events found
// (`detect --c3d-events`), whose read-back check must never find the copy different.
// libFuzzer's -timeout and -rss_limit_mb catch hangs and giant allocations.
//
// Built with -DSTILLPOINT_FUZZ=ON and clang (tests/fuzz/README.md).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cli/run.hpp"
#include "io/c3d_event_writer.hpp"
#include "io/input_error.hpp"
#include "tests/fuzz/fuzz_contract.hpp"

namespace {

void run_command(const std::vector<std::string>& paths, std::initializer_list<const char*> args) {
  std::vector<const char*> argv = {"stillpoint"};
  argv.insert(argv.end(), args.begin(), args.end());
  for (const std::string& p : paths) {
    argv.push_back(p.c_str());
  }
  std::ostringstream out, err;
  const int rc = stillpoint::run(static_cast<int>(argv.size()), argv.data(), out, err);
  stillpoint::fuzz::expect_exit_contract(rc, err.str(), paths, argv[1]);
  // The C3D event writer reads back what it wrote: a difference is its fault, not the file's.
  // (Its whole message at the line's start: a reader's error may quote the input, into which
  // libFuzzer writes the words it sees compared.)
  if (err.str().rfind("stillpoint: error: " + paths[0] +
                          ": byte 0: " + std::string(stillpoint::kC3dReadBackMismatch),
                      0) == 0) {
    std::fprintf(stderr, "the C3D written differs from the one read: %s", err.str().c_str());
    std::abort();
  }
}

constexpr const char* kTypes[3] = {".bvh", ".c3d", ".trc"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const char* bytes = reinterpret_cast<const char*>(data + 1);
  const std::size_t n = size - 1;
  std::vector<std::string> paths;
  if (data[0] % 4 == 3) {
    const char* nul = static_cast<const char*>(std::memchr(bytes, 0, n));
    const std::size_t asf = nul ? static_cast<std::size_t>(nul - bytes) : n;
    paths.push_back(stillpoint::fuzz::write_file(stillpoint::fuzz::temp_file(".asf"), bytes, asf));
    paths.push_back(stillpoint::fuzz::write_file(stillpoint::fuzz::temp_file(".amc"),
                                                 bytes + std::min(asf + 1, n),
                                                 n - std::min(asf + 1, n)));
  } else {
    paths.push_back(
        stillpoint::fuzz::write_file(stillpoint::fuzz::temp_file(kTypes[data[0] % 4]), bytes, n));
  }
  if ((data[0] / 4) % 2 == 1) {
    run_command(paths, {"info", "--threads", "1", "--fps", "50"});
  } else {
    run_command(paths, {"info", "--threads", "1"});
  }
  run_command(paths, {"detect", "--threads", "1"});
  run_command(paths, {"detect", "--threads", "2", "--format", "json", "--references", "all"});
  if (data[0] % 4 == 1) {
    const std::string events = stillpoint::fuzz::temp_file(".c3d");
    run_command(paths, {"detect", "--threads", "1", "--c3d-events", events.c_str()});
    std::remove(events.c_str());
    // The writer on its own, with an event whatever the take's feet: any file it reads.
    try {
      stillpoint::c3d_with_events(std::string_view(bytes, n), paths[0],
                                  {{"Left", "Foot Strike", "fuzz", 0}});
    } catch (const stillpoint::InputError& e) {
      if (e.message().rfind("byte 0: " + std::string(stillpoint::kC3dReadBackMismatch), 0) == 0) {
        std::fprintf(stderr, "the C3D written differs from the one read: %s\n", e.what());
        std::abort();
      }
    }
  }
  for (const std::string& p : paths) {
    std::remove(p.c_str());
  }
  return 0;
}
