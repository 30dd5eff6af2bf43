cmake_minimum_required(VERSION 3.20)
project(stillpoint VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STILLPOINT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STILLPOINT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(STILLPOINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(STILLPOINT_SANITIZE)
  set(static_default OFF)  # the sanitizers' runtimes are shared libraries
else()
  set(static_default ON)
endif()
option(STILLPOINT_STATIC "Link the stillpoint program statically" ${static_default})

# Determinism: no -ffast-math anywhere; x87 is not used on x86_64, and contraction of
# a*b+c into FMA is disabled so that every build type rounds the same way.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(STILLPOINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(STILLPOINT_STATIC)
  # CGAL's exact number types come from GMP and MPFR: take their static archives.
  # Forced, so that a build directory configured before keeps no shared library in its cache.
  foreach(lib gmp gmpxx mpfr)
    find_library(STILLPOINT_${lib}_ARCHIVE NAMES lib${lib}.a REQUIRED)
  endforeach()
  set(GMP_LIBRARY_RELEASE ${STILLPOINT_gmp_ARCHIVE} CACHE FILEPATH "" FORCE)
  set(GMP_LIBRARY_DEBUG ${STILLPOINT_gmp_ARCHIVE} CACHE FILEPATH "" FORCE)
  set(GMPXX_LIBRARIES ${STILLPOINT_gmpxx_ARCHIVE} CACHE FILEPATH "" FORCE)
  set(MPFR_LIBRARIES ${STILLPOINT_mpfr_ARCHIVE} CACHE FILEPATH "" FORCE)
endif()
find_package(CGAL REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Graph's CSR graph and its algorithms are header-only
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp REQUIRED)

add_subdirectory(kernel)
add_subdirectory(io)
add_subdirectory(detect)
add_subdirectory(merge)
add_subdirectory(cli)

if(STILLPOINT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(STILLPOINT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
