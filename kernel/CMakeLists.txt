# kernel: geometry and motion basics. Depends on nothing else in stillpoint.
# CGAL is used only inside exact_predicates.cpp (the seam); no header includes it.
add_library(stillpoint_kernel STATIC
  constraint.cpp
  detection_settings.cpp
  exact_predicates.cpp
  screw.cpp
  sincos_degrees.cpp
  slerp.cpp
  symmetric_eigen3.cpp
  take.cpp
  unit.cpp
  unit_guess.cpp
  worker_pool.cpp
)
target_include_directories(stillpoint_kernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stillpoint_kernel PUBLIC Eigen3::Eigen Threads::Threads PRIVATE CGAL::CGAL)
