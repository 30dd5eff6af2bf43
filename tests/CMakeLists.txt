include(GoogleTest)

set(STILLPOINT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The shared takes (../shared); tests that need them skip when it is absent")

add_executable(stillpoint_tests
  kernel/unit_test.cpp
  kernel/ascii_test.cpp
  kernel/take_test.cpp
  kernel/unit_guess_test.cpp
  kernel/screw_test.cpp
  kernel/sincos_degrees_test.cpp
  kernel/slerp_test.cpp
  kernel/symmetric_eigen3_test.cpp
  kernel/exact_predicates_test.cpp
  kernel/order_statistics_test.cpp
  kernel/parallel_for_test.cpp
  kernel/worker_pool_test.cpp
  detect/elementary_constraint_test.cpp
  detect/noise_floor_test.cpp
  merge/detect_constraints_test.cpp
  merge/determinism_test.cpp
  merge/temporal_graph_test.cpp
  merge/interval_cache_test.cpp
  merge/interval_fit_test.cpp
  detect/object_pair_test.cpp
  io/bvh_parser_test.cpp
  io/c3d_event_writer_test.cpp
  io/c3d_objects_test.cpp
  io/c3d_parameters_test.cpp
  io/c3d_parser_test.cpp
  io/trc_parser_test.cpp
  io/acclaim_test.cpp
  io/file_bytes_test.cpp
  io/input_error_test.cpp
  io/contact_labels_test.cpp
  io/text_format_test.cpp
  io/detection_writer_test.cpp
  io/gait_events_writer_test.cpp
  io/report_summary_test.cpp
  io/plate_contact_match_test.cpp
  io/bvh_kinematics_test.cpp
  io/take_grouping_test.cpp
  io/take_loader_test.cpp
  io/take_json_test.cpp
  io/decimal_test.cpp
  io/gltf_reader_test.cpp
  io/gltf_stream_test.cpp
  io/clip_listing_test.cpp
  io/fbx_reader_test.cpp
  io/blender_export_test.cpp
  io/frame_grid_test.cpp
  io/shared_takes_test.cpp
  cli/run_test.cpp
  cli/compare_batch_test.cpp
  merge/scenario_test.cpp
  merge/real_takes_test.cpp
  merge/real_take_invariance_test.cpp
  merge/props_test.cpp
  merge/world_implication_test.cpp
  merge/skeleton_implication_test.cpp
  merge/gait_events_test.cpp
)
target_include_directories(stillpoint_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stillpoint_tests PRIVATE stillpoint_cli stillpoint_io stillpoint_merge
  GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(stillpoint_tests PRIVATE
  STILLPOINT_SHARED_DIR="${STILLPOINT_SHARED_DIR}"
  STILLPOINT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(stillpoint_tests stillpoint-gltf)  # glTF takes are read through it
gtest_discover_tests(stillpoint_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(cli)

# The fuzz targets (tests/fuzz) replayed on their seed corpus, without libFuzzer.
function(fuzz_replay target libs glob)
  add_executable(${target}_replay fuzz/${target}.cpp fuzz/replay_main.cpp)
  target_include_directories(${target}_replay PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target}_replay PRIVATE ${libs})
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${glob})
  list(SORT inputs)
  add_test(NAME fuzz_replay.${target} COMMAND ${target}_replay ${inputs})
endfunction()
fuzz_replay(take_reader_fuzzer stillpoint_cli "take_*")
fuzz_replay(compare_fuzzer stillpoint_cli "compare_*")
fuzz_replay(detection_fuzzer stillpoint_merge "detection_*")

# glTF goes through Assimp in a helper process, out of the replays' and libFuzzer's reach:
# structured mutations of a small take through the whole program, the same 60 every run
# (tests/fuzz/mutate_gltf.py; more by hand with other seeds). Seed 7's include a NaN key
# that the program before 2026-12-14's checks read without an error.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME fuzz.gltf_mutations
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/mutate_gltf.py
                   $<TARGET_FILE:stillpoint> 7 60 ${CMAKE_CURRENT_BINARY_DIR}/gltf_mutations)
endif()
