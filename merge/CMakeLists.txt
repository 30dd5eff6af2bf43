# merge: the temporal graph and the reduction to the final constraint set. Depends on detect.
# Boost.Graph is used only here.
add_library(stillpoint_merge STATIC
  detect_constraints.cpp
  interval_fit.cpp
  reduction.cpp
  skeleton_implication.cpp
  world_implication.cpp
  temporal_graph.cpp
)
target_link_libraries(stillpoint_merge PUBLIC stillpoint_detect Boost::headers)
