# Benchmarks: never part of the test run. Run build/bench/stillpoint_bench.
add_executable(stillpoint_bench bench_main.cpp bvh_parse_bench.cpp detection_bench.cpp
  report_bench.cpp kernel_bench.cpp)
target_link_libraries(stillpoint_bench PRIVATE stillpoint_io stillpoint_merge
  benchmark::benchmark)
target_compile_definitions(stillpoint_bench PRIVATE
  STILLPOINT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")

# The paper's experiments (docs/experiments.md): bench/run_experiments.sh runs it.
add_executable(stillpoint_experiments paper_experiments.cpp)
target_link_libraries(stillpoint_experiments PRIVATE stillpoint_io stillpoint_merge)
