// The helper's byte stream carries a take exactly, carries errors, and refuses damage.

#include <sstream>

#include <gtest/gtest.h>

#include "io/gltf_stream.hpp"

namespace stillpoint {
namespace {

GltfTake sample() {
  GltfTake t;
  t.frames = 3;
  t.frame_time = 1.0 / 30.0;
  t.metres_per_unit = 0.0254;
  t.unit_reason = "FBX UnitScaleFactor 2.54 (centimetres per unit)";
  t.up = {0.0, 0.0, -1.0};
  t.clips = {{0, "idle", false}, {0, "walk", true}};
  t.moving_channels = 93;
  t.sparse_channels = 12;
  for (int k = 0; k < 2; ++k) {
    Object o;
    o.name = k == 0 ? "Hips" : "mug";
    if (k == 1) {
      o.parent = 0;
      o.zone_point_in_parent = 1;  // the Hips' second zone point
    }
    o.prop = k == 1;
    o.zone.push_back({0.1, -0.2, 1e-300});
    for (std::size_t f = 0; f < t.frames; ++f) {
      RigidTransform w;
      w.rotation << 0, -1, 0, 1, 0, 0, 0, 0, 1;
      w.translation = {0.1 * static_cast<double>(f), 1.0 / 3.0, -7e7};
      o.world.push_back(w);
    }
    t.objects.push_back(o);
  }
  return t;
}

std::string bytes_of(const GltfTake& t) {
  std::ostringstream out;
  write_gltf_stream(out, t);
  return out.str();
}

TEST(GltfStream, RoundTripIsExact) {
  const GltfTake t = sample();
  const GltfTake back = read_gltf_stream(bytes_of(t), "x.glb");
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.frames, 3u);
  EXPECT_EQ(back.frame_time, t.frame_time);
  EXPECT_EQ(back.metres_per_unit, t.metres_per_unit);
  EXPECT_EQ(back.unit_reason, t.unit_reason);
  EXPECT_EQ(back.up, t.up);
  EXPECT_EQ(back.moving_channels, 93u);
  EXPECT_EQ(back.sparse_channels, 12u);
  ASSERT_EQ(back.clips.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.clips[k].name, t.clips[k].name);
    EXPECT_EQ(back.clips[k].read, t.clips[k].read);
  }
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.objects[k].name, t.objects[k].name);
    EXPECT_EQ(back.objects[k].parent, t.objects[k].parent);
    EXPECT_EQ(back.objects[k].prop, t.objects[k].prop);
    EXPECT_EQ(back.objects[k].zone, t.objects[k].zone);
    EXPECT_EQ(back.objects[k].zone_point_in_parent, t.objects[k].zone_point_in_parent);
    for (std::size_t f = 0; f < 3; ++f) {
      EXPECT_EQ(back.objects[k].world[f].rotation, t.objects[k].world[f].rotation);
      EXPECT_EQ(back.objects[k].world[f].translation, t.objects[k].world[f].translation);
    }
  }
}

TEST(GltfStream, CarriesTheReadersError) {
  std::ostringstream out;
  write_gltf_stream_error(out, InputError("ignored", 12, "no animation"));
  try {
    read_gltf_stream(out.str(), "table.glb");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "table.glb:12: no animation");
  }
}

TEST(GltfStream, RefusesTruncatedOrDamagedStreams) {
  const std::string good = bytes_of(sample());
  for (std::size_t n = 0; n < good.size(); n += 7) {
    EXPECT_THROW(read_gltf_stream(good.substr(0, n), "t.glb"), InputError) << n;
  }
  EXPECT_THROW(read_gltf_stream(good + "x", "t.glb"), InputError);
  // A huge object count must be refused before anything is allocated.
  std::string huge = good;
  const std::size_t count_at = std::string("stillpoint-gltf/1\n").size() + 1 + 8 + 8;
  for (std::size_t i = 0; i < 8; ++i) {
    huge[count_at + i] = '\xff';
  }
  EXPECT_THROW(read_gltf_stream(huge, "t.glb"), InputError);
  // More channels skipping frames than channels moving.
  GltfTake odd = sample();
  odd.sparse_channels = 94;
  EXPECT_THROW(read_gltf_stream(bytes_of(odd), "t.glb"), InputError);
}

}  // namespace
}  // namespace stillpoint
