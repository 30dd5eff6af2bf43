#include "io/file_bytes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/input_error.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

TEST(FileBytes, ReadsEveryByteAndNamesTheFileWhenItCannot) {
  const std::string bytes("text\r\n\0binary\xff", 14);
  const test::TempFile f(bytes, "take.c3d");
  EXPECT_EQ(file_bytes(f.path(), "a C3D file"), bytes);
  const std::string dir = std::filesystem::path(f.path()).parent_path().string();
  try {
    file_bytes(dir, "a BVH file");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir);
    EXPECT_EQ(e.message(), "is a directory, expected a BVH file");
  }
  try {
    file_bytes(dir + "/missing.bvh", "a BVH file");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stillpoint
