// read_gltf end to end, through the stillpoint-gltf helper, on small glTF files written here
// (JSON with the keys in an embedded base64 buffer).

#include "io/gltf_reader.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

std::string base64(const std::vector<float>& values) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes(values.size() * sizeof(float));
  std::memcpy(bytes.data(), values.data(), bytes.size());  // glTF is little-endian, as x86
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t{bytes[i]} << 16) |
                            (i + 1 < bytes.size() ? std::uint32_t{bytes[i + 1]} << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint32_t{bytes[i + 2]} : 0);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

// One node, "Box", whose translation is keyed at `times` (seconds) to (x, 0, 0), linearly.
std::string box_gltf(const std::vector<float>& times, const std::vector<float>& xs) {
  std::vector<float> data = times;
  for (const float x : xs) {
    data.insert(data.end(), {x, 0.0f, 0.0f});
  }
  const std::size_t n = times.size();
  const std::string count = std::to_string(n);
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
         R"("nodes":[{"name":"Box"}],)"
         R"("buffers":[{"byteLength":)" +
         std::to_string(data.size() * 4) + R"(,"uri":"data:application/octet-stream;base64,)" +
         base64(data) + R"("}],)" + R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" +
         std::to_string(n * 4) + R"(},{"buffer":0,"byteOffset":)" + std::to_string(n * 4) +
         R"(,"byteLength":)" + std::to_string(n * 12) + R"(}],)" +
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" + count +
         R"(,"type":"SCALAR","min":[)" + std::to_string(times.front()) + R"(],"max":[)" +
         std::to_string(times.back()) + R"(]},)" +
         R"({"bufferView":1,"componentType":5126,"count":)" + count +
         R"(,"type":"VEC3"}],)"
         R"("animations":[{"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}],)"
         R"("samplers":[{"input":0,"output":1,"interpolation":"LINEAR"}]}]})";
}

TEST(GltfReader, SkippedKeysAreFramesOfTheKeysGrid) {
  // 24 fps keys with frame 3 left out, as exporters that drop redundant keys write them.
  const test::TempFile f(box_gltf({0.0f, 1.0f / 24, 2.0f / 24, 4.0f / 24}, {0, 1, 2, 4}),
                         "box.gltf");
  const GltfTake take = read_gltf(f.path(), 0);
  ASSERT_EQ(take.frames, 5u);
  EXPECT_NEAR(take.frame_time, 1.0 / 24, 1e-7);
  ASSERT_EQ(take.objects.size(), 1u);
  EXPECT_EQ(take.objects[0].name, "Box");
  EXPECT_TRUE(take.objects[0].prop);
  const double xs[] = {0, 1, 2, 3, 4};  // frame 3 interpolated between its neighbours
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(take.objects[0].world[k].translation.x(), xs[k], 1e-5) << k;
  }
}

TEST(GltfReader, KeysOffAnyFrameGridAreAnError) {
  const test::TempFile f(box_gltf({0.0f, 0.1f, 0.25f}, {0, 1, 2}), "box.gltf");
  try {
    read_gltf(f.path(), 0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no regular grid"), std::string::npos) << e.what();
  }
}

TEST(GltfReader, OneKeyIsNotAnAnimation) {
  const test::TempFile f(box_gltf({0.5f}, {1}), "box.gltf");
  try {
    read_gltf(f.path(), 0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than two key times"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stillpoint
