# libFuzzer targets (clang only; -DSTILLPOINT_FUZZ=ON, which builds every library for them).
add_executable(take_reader_fuzzer take_reader_fuzzer.cpp)
target_include_directories(take_reader_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(take_reader_fuzzer PRIVATE stillpoint_cli)
target_link_options(take_reader_fuzzer PRIVATE -fsanitize=fuzzer)
add_executable(compare_fuzzer compare_fuzzer.cpp)
target_include_directories(compare_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(compare_fuzzer PRIVATE stillpoint_cli)
target_link_options(compare_fuzzer PRIVATE -fsanitize=fuzzer)
