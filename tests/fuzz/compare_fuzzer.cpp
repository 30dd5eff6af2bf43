// libFuzzer target: `stillpoint compare` on a report or a labels file of any bytes, in
// process. The input's first byte picks which file is fuzzed (even: the JSON report, odd: the
// contact labels CSV); the other is a valid one, the seeds'. The contract checked is
// take_reader_fuzzer's (fuzz_contract.hpp): exit code 0 or 1, and on 1 one line naming the
// file.
//
// Built with -DSTILLPOINT_FUZZ=ON and clang (tests/fuzz/README.md).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>

#include "cli/run.hpp"
#include "tests/fuzz/fuzz_contract.hpp"

namespace {

// A report of two feet over 120 frames (the seeds are other, valid files).
constexpr const char* kReport =
    R"({"schema":"stillpoint/1","take":{"files":["walk.bvh"],"frames":120,"file_first_frame":0,)"
    R"("fps":120.0,"frame_time":0.00833333,"unit":"cmu","metres_per_unit":0.05644444444444444},)"
    R"("constraints":[{"object":"LeftAnkle","reference":"world","kind":"point","start":31,)"
    R"("end":119,"point":[1,2,3],"local_point":[0,0,0],"max_drift":0.1},)"
    R"({"object":"RightAnkle","reference":"world","kind":"rigid","start":0,"end":45,)"
    R"("point":[1,2,3],"local_point":[0,0,0],"max_drift":0.1}]})";
// Labels for the report's 120 frames.
std::string labels_csv() {
  std::string s = "frame,LeftAnkle,RightAnkle\n";
  for (int f = 0; f < 120; ++f) {
    s += std::to_string(f) + (f < 60 ? ",1" : ",0") + (f > 30 ? ",1\n" : ",0\n");
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const std::string stem = stillpoint::fuzz::temp_file("");
  const char* bytes = reinterpret_cast<const char*>(data + 1);
  const bool fuzz_report = data[0] % 2 == 0;
  const std::string report =
      fuzz_report ? stillpoint::fuzz::write_file(stem + ".json", bytes, size - 1)
                  : stillpoint::fuzz::write_file(stem + ".json", kReport,
                                                 std::char_traits<char>::length(kReport));
  static const std::string kLabels = labels_csv();
  const std::string labels =
      fuzz_report ? stillpoint::fuzz::write_file(stem + ".csv", kLabels.data(), kLabels.size())
                  : stillpoint::fuzz::write_file(stem + ".csv", bytes, size - 1);
  const std::string& fuzzed = fuzz_report ? report : labels;
  for (const char* format : {"text", "json"}) {
    const char* argv[] = {"stillpoint",   "compare",  report.c_str(),
                          labels.c_str(), "--format", format};
    std::ostringstream out, err;
    const int rc = stillpoint::run(6, argv, out, err);
    stillpoint::fuzz::expect_exit_contract(rc, err.str(), fuzzed, "compare");
  }
  std::remove(report.c_str());
  std::remove(labels.c_str());
  return 0;
}
