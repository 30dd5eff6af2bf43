#pragma once
// Helpers shared by the tests: temporary files and the location of the shared takes.

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "kernel/constraint.hpp"

namespace stillpoint::test {

// A constraint of `object` against `reference` (nullopt: the world) over [start, end], its
// geometry left at zero.
inline Constraint constraint(std::size_t object, std::optional<std::size_t> reference,
                             std::size_t start, std::size_t end,
                             ConstraintKind kind = ConstraintKind::point) {
  Constraint c;
  c.object = object;
  c.reference = reference;
  c.kind = kind;
  c.start = start;
  c.end = end;
  return c;
}

// The shared takes folder (../shared/data/mocap), or "" when it is absent.
inline std::string shared_mocap_dir() {
  const std::filesystem::path dir = std::filesystem::path(STILLPOINT_SHARED_DIR) / "data" / "mocap";
  return std::filesystem::is_directory(dir) ? dir.string() : std::string();
}

// In a test body: declares `name`, the shared takes folder, and skips the test when it is
// absent (GTEST_SKIP returns from the test body, so this cannot be a function).
#define STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(name)                  \
  const std::string name = ::stillpoint::test::shared_mocap_dir(); \
  if (name.empty()) {                                              \
    GTEST_SKIP() << "../shared/data/mocap is absent";              \
  }

// The ManipNet take of the shared folder `dir`: the mug and the two hands, one take.
inline std::vector<std::string> manipnet_mug_files(const std::string& dir) {
  return {dir + "/manipnet_mug1_object.bvh", dir + "/manipnet_mug1_leftHand.bvh",
          dir + "/manipnet_mug1_rightHand.bvh"};
}

// Whether a joint is part of a foot by its name: an ankle, foot or toe joint, not an end.
inline bool is_foot_joint(const std::string& name) {
  std::string n = name;
  for (char& c : n) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return (n.find("ankle") != std::string::npos || n.find("foot") != std::string::npos ||
          n.find("toe") != std::string::npos) &&
         n.find("end") == std::string::npos;
}

inline std::string bundled_take() {
  return std::string(STILLPOINT_TEST_DATA) + "/cmu_131_01_start_walk_stop.bvh";
}

// A file under the system temporary folder holding `text`, removed when it goes out of scope.
class TempFile {
 public:
  explicit TempFile(const std::string& text, const std::string& name = "take.bvh") {
    static int counter = 0;
    dir_ = std::filesystem::temp_directory_path() /
           ("stillpoint_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / name).string();
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::filesystem::path dir_;
  std::string path_;
};

}  // namespace stillpoint::test
