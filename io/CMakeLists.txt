# io: take readers and report writers. Depends on kernel only.
add_library(stillpoint_io STATIC
  bvh_kinematics.cpp
  bvh_parser.cpp
  c3d_objects.cpp
  c3d_parameters.cpp
  c3d_parser.cpp
  trc_parser.cpp
  acclaim_parser.cpp
  acclaim_objects.cpp
  c3d_event_writer.cpp
  clip_listing.cpp
  constraint_csv_writer.cpp
  contact_comparison.cpp
  contact_labels.cpp
  detection_writer.cpp
  file_bytes.cpp
  frame_grid.cpp
  gait_events_writer.cpp
  labelled_event_match.cpp
  plate_contact_match.cpp
  gltf_reader.cpp
  gltf_stream.cpp
  html_report_writer.cpp
  report_summary.cpp
  take_grouping.cpp
  take_json.cpp
  take_loader.cpp
  sparse_keys_note.cpp
  take_summary_writer.cpp
)
target_link_libraries(stillpoint_io PUBLIC stillpoint_kernel PRIVATE nlohmann_json::nlohmann_json)
# Assimp runs in a helper process, next to the stillpoint program (gltf_reader.hpp says why).
add_executable(stillpoint-gltf gltf_helper.cpp gltf_assimp.cpp gltf_samplers.cpp)
target_link_libraries(stillpoint-gltf PRIVATE stillpoint_io assimp::assimp nlohmann_json::nlohmann_json)
set_target_properties(stillpoint-gltf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli)
target_compile_definitions(stillpoint_io PRIVATE
  STILLPOINT_GLTF_HELPER_DIR="${PROJECT_BINARY_DIR}/cli")
