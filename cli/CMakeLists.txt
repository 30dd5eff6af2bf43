# cli: the stillpoint program. Thin: option parsing, then calls into the libraries.
add_library(stillpoint_cli STATIC
  batch_command.cpp
  detection_options.cpp
  process_memory.cpp
  run.cpp
)
target_link_libraries(stillpoint_cli PUBLIC stillpoint_io stillpoint_merge stillpoint_detect
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(stillpoint main.cpp)
target_link_libraries(stillpoint PRIVATE stillpoint_cli)
# The glTF helper is run by the program, so it is built with it.
add_dependencies(stillpoint stillpoint-gltf)
if(STILLPOINT_STATIC)
  # Static: no dynamic loader, relocations or shared libraries to page in at every start
  # (about 2 ms of the 10 ms budget for a 500-frame take; docs/benchmarks.md).
  target_link_options(stillpoint PRIVATE -static)
endif()
