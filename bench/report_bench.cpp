// Report writing speed: the text and JSON reports of the whole detection of the bundled CMU
// take (31 segments against the world), written to memory.

#include <sstream>
#include <string>

#include <benchmark/benchmark.h>

#include "cli/detection_counts.hpp"
#include "io/detection_writer.hpp"
#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"

namespace {

using namespace stillpoint;

struct Detected {
  Take take;
  DetectionSettings settings;
  Detection detection;
};

const Detected& detected() {
  static const Detected d = [] {
    Detected x{load_take({std::string(STILLPOINT_TEST_DATA) + "/cmu_131_01_start_walk_stop.bvh"}),
               DetectionSettings{},
               {}};
    x.detection = detect_constraints(x.take, x.settings, 1);
    return x;
  }();
  return d;
}

template <class Write>
void write_report(benchmark::State& state, const Write& write) {
  const Detected& d = detected();
  const DetectionCounts counts = detection_counts(d.detection, d.take);
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    write(out, d, counts);
    bytes += out.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["constraints"] = static_cast<double>(d.detection.constraints.size());
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
}

void BM_WriteDetectionText(benchmark::State& state) {
  write_report(state, [](std::ostream& o, const Detected& d, const DetectionCounts& c) {
    write_detection_text(o, d.take, d.settings, d.detection.constraints, c);
  });
}
BENCHMARK(BM_WriteDetectionText)->Unit(benchmark::kMicrosecond);

void BM_WriteDetectionJson(benchmark::State& state) {
  write_report(state, [](std::ostream& o, const Detected& d, const DetectionCounts& c) {
    write_detection_json(o, d.take, d.settings, d.detection.constraints, c);
  });
}
BENCHMARK(BM_WriteDetectionJson)->Unit(benchmark::kMicrosecond);

}  // namespace
