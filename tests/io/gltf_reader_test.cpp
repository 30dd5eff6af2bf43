// read_gltf end to end, through the stillpoint-gltf helper, on small glTF files written here
// (JSON with the keys in an embedded base64 buffer).

#include "io/gltf_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "io/input_error.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

// The message of the InputError that read_gltf throws on `path`; "no error" when it reads it.
std::string read_error(const std::string& path) {
  try {
    read_gltf(path, 0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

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

// An animation keyed at `times` (seconds), linearly, on `nodes` (all by one sampler), of
// `path`: translations (x, 0, 0), scales (x, x, x) or rotations (0, 0, 0, x) (glTF's x, y,
// z, w: x = 1 is the identity, x = 0 no rotation at all); unnamed when `name` is empty.
struct KeyedChannel {
  std::string name;
  std::vector<int> nodes;
  std::vector<float> times;
  std::vector<float> xs;
  std::string path = "translation";
  std::string interpolation = "LINEAR";
  // When given, the output values themselves in place of xs: 3 (4 for a rotation) numbers a
  // value, three values a key for CUBICSPLINE (in-tangent, value, out-tangent).
  std::vector<float> values = {};
};

// `boxes` nodes, "Box" (one) or "Box0", "Box1", ..., and `animations`, in one buffer: each
// animation's times, then its positions.
std::string keyed_gltf(int boxes, const std::vector<KeyedChannel>& animations) {
  std::vector<float> data;
  std::string views, accessors, anims;
  for (std::size_t a = 0; a < animations.size(); ++a) {
    const KeyedChannel& k = animations[a];
    const std::size_t offset = data.size() * 4;
    const std::string count = std::to_string(k.times.size());
    data.insert(data.end(), k.times.begin(), k.times.end());
    const bool rotation = k.path == "rotation";
    data.insert(data.end(), k.values.begin(), k.values.end());
    for (const float x : k.values.empty() ? k.xs : std::vector<float>{}) {
      if (rotation) {
        data.insert(data.end(), {0.0f, 0.0f, 0.0f, x});
      } else if (k.path == "scale") {
        data.insert(data.end(), {x, x, x});
      } else {
        data.insert(data.end(), {x, 0.0f, 0.0f});
      }
    }
    const std::string sep = a ? "," : "";
    views += sep + R"({"buffer":0,"byteOffset":)" + std::to_string(offset) + R"(,"byteLength":)" +
             std::to_string(k.times.size() * 4) + R"(},{"buffer":0,"byteOffset":)" +
             std::to_string(offset + k.times.size() * 4) + R"(,"byteLength":)" +
             std::to_string(k.values.empty() ? k.xs.size() * (rotation ? 16 : 12)
                                             : k.values.size() * 4) +
             "}";
    const std::string output_count =
        k.values.empty() ? count : std::to_string(k.values.size() / (rotation ? 4 : 3));
    const std::string input = std::to_string(2 * a), output = std::to_string(2 * a + 1);
    accessors += sep + R"({"bufferView":)" + input + R"(,"componentType":5126,"count":)" + count +
                 R"(,"type":"SCALAR","min":[)" + std::to_string(k.times.front()) + R"(],"max":[)" +
                 std::to_string(k.times.back()) + R"(]},{"bufferView":)" + output +
                 R"(,"componentType":5126,"count":)" + output_count + R"(,"type":")" +
                 (rotation ? "VEC4" : "VEC3") + R"("})";
    std::string channels;
    for (std::size_t n = 0; n < k.nodes.size(); ++n) {
      channels += std::string(n ? "," : "") + R"({"sampler":0,"target":{"node":)" +
                  std::to_string(k.nodes[n]) + R"(,"path":")" + k.path + R"("}})";
    }
    anims += sep + "{" + (k.name.empty() ? std::string() : R"("name":")" + k.name + R"(",)") +
             R"("channels":[)" + channels + R"(],"samplers":[{"input":)" + input + R"(,"output":)" +
             output + R"(,"interpolation":")" + k.interpolation + R"("}]})";
  }
  std::string scene_nodes, nodes;
  for (int k = 0; k < boxes; ++k) {
    const std::string i = std::to_string(k);
    scene_nodes += (k ? "," : "") + i;
    nodes += std::string(k ? "," : "") + R"({"name":"Box)" + (boxes > 1 ? i : "") + R"("})";
  }
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[)" + scene_nodes +
         R"(]}],"nodes":[)" + nodes + R"(],"buffers":[{"byteLength":)" +
         std::to_string(data.size() * 4) + R"(,"uri":"data:application/octet-stream;base64,)" +
         base64(data) + R"("}],"bufferViews":[)" + views + R"(],"accessors":[)" + accessors +
         R"(],"animations":[)" + anims + "]}";
}

// `boxes` nodes whose translations are keyed at `times` to (x, 0, 0), by one animation.
std::string box_gltf(const std::vector<float>& times, const std::vector<float>& xs, int boxes = 1) {
  std::vector<int> all(static_cast<std::size_t>(boxes));
  for (int k = 0; k < boxes; ++k) {
    all[static_cast<std::size_t>(k)] = k;
  }
  return keyed_gltf(boxes, {{"", all, times, xs}});
}

// Two boxes and two animations at 30 fps: "Walk" moves Box0 on 3 frames (x = 0, 1, 2), "Run"
// moves `second_node` on 5 (x = 10...50).
std::string two_animations_gltf(int second_node) {
  return keyed_gltf(2, {{"Walk", {0}, {0.0f, 1.0f / 30, 2.0f / 30}, {0, 1, 2}},
                        {"Run",
                         {second_node},
                         {0.0f, 1.0f / 30, 2.0f / 30, 3.0f / 30, 4.0f / 30},
                         {10, 20, 30, 40, 50}}});
}

// A second animation of the same node is another take (a file of clips): the take is the
// first one's, not the two mixed (the second's keys on the first's node, on a grid of both).
TEST(GltfReader, AnAnimationOfNodesAlreadyMovedIsAnotherTake) {
  const test::TempFile clips(two_animations_gltf(0), "clips.gltf");
  const GltfTake take = read_gltf(clips.path(), 0);
  ASSERT_EQ(take.frames, 3u);
  ASSERT_EQ(take.objects.size(), 1u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(take.objects[0].world[k].translation.x(), static_cast<double>(k), 1e-6) << k;
  }
  // Animations of different nodes are parts of one take (HUMOTO's body and object).
  const test::TempFile parts(two_animations_gltf(1), "parts.gltf");
  const GltfTake both = read_gltf(parts.path(), 0);
  ASSERT_EQ(both.frames, 5u);
  ASSERT_EQ(both.objects.size(), 2u);
  EXPECT_NEAR(both.objects[1].world[4].translation.x(), 50.0, 1e-5);
  EXPECT_NEAR(both.objects[0].world[4].translation.x(), 2.0, 1e-6);  // held after its keys
  ASSERT_EQ(both.clips.size(), 2u);
  EXPECT_TRUE(both.clips[0].read && both.clips[1].read);
}

// Every clip is listed with whether it was read, and a clip may be chosen by name or by its
// 1-based number; the one chosen replaces the default among those keying the same node.
TEST(GltfReader, AClipIsChosenByNameOrNumber) {
  const test::TempFile clips(two_animations_gltf(0), "clips.gltf");
  const GltfTake walk = read_gltf(clips.path(), 0);
  ASSERT_EQ(walk.clips.size(), 2u);
  EXPECT_EQ(walk.clips[0].name, "Walk");
  EXPECT_EQ(walk.clips[1].name, "Run");
  EXPECT_TRUE(walk.clips[0].read);
  EXPECT_FALSE(walk.clips[1].read);
  for (const char* choice : {"Run", "2"}) {
    const GltfTake run = read_gltf(clips.path(), 3, choice);
    ASSERT_EQ(run.frames, 5u) << choice;
    ASSERT_EQ(run.objects.size(), 1u);
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_NEAR(run.objects[0].world[k].translation.x(), 10.0 * static_cast<double>(k + 1), 1e-5);
    }
    EXPECT_FALSE(run.clips[0].read);
    EXPECT_TRUE(run.clips[1].read);
    EXPECT_EQ(run.clips[1].file, 3u);
  }
  EXPECT_EQ(read_gltf(clips.path(), 0, "1").frames, 3u);
  for (const std::string missing : {"Sprint", "0", "3", "run"}) {
    try {
      read_gltf(clips.path(), 0, missing);
      ADD_FAILURE() << missing;
    } catch (const InputError& e) {
      EXPECT_EQ(e.message(), "no animation '" + missing +
                                 "', expected the name or the number (1 to 2) of one of its "
                                 "animations: 'Walk', 'Run'");
      EXPECT_EQ(e.file(), clips.path());
    }
  }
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

// Two boxes at 24 fps: Box1 keyed on every frame 0-4 (the grid), Box0 by `sparse` on frames 0
// and 4 only, so that frames 1-3 are Box0's sampler's to fill.
std::string sparse_and_dense_gltf(KeyedChannel sparse) {
  sparse.nodes = {0};
  sparse.times = {0.0f, 4.0f / 24};
  const std::vector<float> grid = {0.0f, 1.0f / 24, 2.0f / 24, 3.0f / 24, 4.0f / 24};
  return keyed_gltf(2, {sparse, {"", {1}, grid, {0, 1, 2, 3, 4}}});
}

// STEP holds a key's value until the next key (glTF 2.0, "Animation samplers").
TEST(GltfReader, StepKeysHoldUntilTheNextKey) {
  KeyedChannel step;
  step.xs = {0, 4};
  step.interpolation = "STEP";
  const test::TempFile f(sparse_and_dense_gltf(step), "step.gltf");
  const GltfTake take = read_gltf(f.path(), 0);
  ASSERT_EQ(take.frames, 5u);
  ASSERT_EQ(take.objects.size(), 2u);
  const double xs[] = {0, 0, 0, 0, 4};
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(take.objects[0].world[k].translation.x(), xs[k]) << k;
    EXPECT_NEAR(take.objects[1].world[k].translation.x(), static_cast<double>(k), 1e-6) << k;
  }
}

// CUBICSPLINE follows the Hermite curve of the keys' values and tangents (glTF 2.0,
// Appendix C), not a straight line between the values.
TEST(GltfReader, CubicSplineKeysFollowTheirTangents) {
  // x from 0, leaving at 48 units/s, to 4, arriving at rest: over dt = 4/24 s, at s of the
  // way, x = dt 48 (s^3 - 2 s^2 + s) + 4 (3 s^2 - 2 s^3).
  KeyedChannel cubic;
  cubic.interpolation = "CUBICSPLINE";
  cubic.values = {0, 0, 0, 0, 0, 0, 48, 0, 0,   // key 0: in-tangent, value, out-tangent
                  0, 0, 0, 4, 0, 0, 0,  0, 0};  // key 1
  const test::TempFile f(sparse_and_dense_gltf(cubic), "cubic.gltf");
  const GltfTake take = read_gltf(f.path(), 0);
  ASSERT_EQ(take.frames, 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const double s = static_cast<double>(k) / 4.0;
    const double x = 4.0 / 24 * 48 * (s * s * s - 2 * s * s + s) + 4 * (3 * s * s - 2 * s * s * s);
    EXPECT_NEAR(take.objects[0].world[k].translation.x(), x, 1e-6) << k;
  }
  EXPECT_GT(take.objects[0].world[1].translation.x(), 1.5);  // a line would be at 1

  // A rotation's components follow the curve and are normalised: from the identity to 90
  // degrees about z, both at rest, a quarter of the way is 13.2 degrees (slerp: 22.5).
  KeyedChannel turn;
  turn.path = "rotation";
  turn.interpolation = "CUBICSPLINE";
  const float c = std::sqrt(0.5f);
  turn.values = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,   // key 0: the identity (x, y, z, w)
                 0, 0, 0, 0, 0, 0, c, c, 0, 0, 0, 0};  // key 1: 90 degrees about z
  const test::TempFile g(sparse_and_dense_gltf(turn), "turn.gltf");
  const GltfTake turned = read_gltf(g.path(), 0);
  ASSERT_EQ(turned.frames, 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const double s = static_cast<double>(k) / 4.0;
    const double h01 = 3 * s * s - 2 * s * s * s;
    const double z = h01 * c, w = (1 - h01) + h01 * c;
    const double expected = 2 * std::atan2(z, w);
    const Eigen::AngleAxisd r(turned.objects[0].world[k].rotation);
    EXPECT_NEAR(r.angle() * (r.axis().z() < 0 ? -1 : 1), expected, 1e-6) << k;
  }
  EXPECT_NEAR(Eigen::AngleAxisd(turned.objects[0].world[1].rotation).angle() * 180 / M_PI, 13.21,
              0.01);
}

// A node keyed to the same value on every key is still, and one without a mesh or a bone above
// animated nodes is a container (an armature object), no object; but a cubic spline with
// tangents leaves its keys between them, so such a node moves and is an object.
TEST(GltfReader, ANodeKeyedConstantAlongACubicSplineWithTangentsMoves) {
  for (const float tangent : {0.0f, 24.0f}) {
    KeyedChannel rig;
    rig.interpolation = "CUBICSPLINE";
    rig.values = {0,       0, 0, 0, 0, 0, tangent, 0, 0,   // key 0: at 0, leaving at `tangent`
                  tangent, 0, 0, 0, 0, 0, 0,       0, 0};  // key 1: back at 0
    // Box0 (the rig) holds Box1 (keyed on every frame).
    std::string text = sparse_and_dense_gltf(rig);
    const std::string roots = R"("scenes":[{"nodes":[0,1]}])";
    const std::string parent = R"({"name":"Box0"})";
    ASSERT_NE(text.find(roots), std::string::npos);
    ASSERT_NE(text.find(parent), std::string::npos);
    text.replace(text.find(roots), roots.size(), R"("scenes":[{"nodes":[0]}])");
    text.replace(text.find(parent), parent.size(), R"({"name":"Box0","children":[1]})");
    const test::TempFile f(text, "rig.gltf");
    const GltfTake take = read_gltf(f.path(), 0);
    ASSERT_EQ(take.frames, 5u);
    if (tangent == 0.0f) {
      ASSERT_EQ(take.objects.size(), 1u);
      EXPECT_EQ(take.objects[0].name, "Box1");
    } else {
      ASSERT_EQ(take.objects.size(), 2u);
      EXPECT_EQ(take.objects[0].name, "Box0");
      // A quarter of the way: dt (h10 + h11) tangent, 0.375 (the child, keyed at x = 1, at
      // 1.375).
      const double s4 = 0.25, dt = 4.0 / 24;
      const double x =
          dt * tangent * ((s4 * s4 * s4 - 2 * s4 * s4 + s4) + (s4 * s4 * s4 - s4 * s4));
      EXPECT_NEAR(x, 0.375, 1e-12);
      EXPECT_NEAR(take.objects[0].world[1].translation.x(), x, 1e-6);
      EXPECT_NEAR(take.objects[1].world[1].translation.x(), x + 1.0, 1e-6);
    }
  }
}

// A sampler that cannot be read is an error naming it, not a guess.
TEST(GltfReader, SamplersThatCannotBeReadAreAnError) {
  struct Case {
    std::string interpolation;
    std::vector<float> xs, values;
    std::string message;  // after the path
  };
  const Case cases[] = {
      {"SMOOTH",
       {0, 4},
       {},
       ": animation 1 channel 1's interpolation is 'SMOOTH', expected LINEAR, STEP or "
       "CUBICSPLINE"},
      {"CUBICSPLINE",
       {},
       {0, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0},  // four values for two keys
       ": animation 1 sampler 1 is CUBICSPLINE with 2 keys and 4 output values, expected three "
       "per key (in-tangent, value, out-tangent)"},
      {"CUBICSPLINE",
       {},
       {0, 0, 0, 0, 0, 0, std::numeric_limits<float>::quiet_NaN(), 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0},
       ": animation 1 sampler 1's tangents of key 1 are not finite or beyond 1e12 (file units), "
       "expected finite tangents within it"}};
  for (const Case& c : cases) {
    KeyedChannel channel;
    channel.interpolation = c.interpolation;
    channel.xs = c.xs;
    channel.values = c.values;
    const test::TempFile f(sparse_and_dense_gltf(channel), "sampler.gltf");
    EXPECT_EQ(read_error(f.path()), f.path() + c.message);
  }
}

TEST(GltfReader, KeysOffAnyFrameGridAreAnError) {
  const test::TempFile f(box_gltf({0.0f, 0.1f, 0.25f}, {0, 1, 2}), "box.gltf");
  const std::string error = read_error(f.path());
  EXPECT_NE(error.find("no regular grid"), std::string::npos) << error;
}

// Three keys, 1 ms and then 100 s apart, make a grid of 100 001 frames; thirty nodes on it
// would be 3 million poses (275 MiB) from a file of 3 KB: refused before they are made.
TEST(GltfReader, PosesAreBoundedByWhatTheKeysDescribe) {
  const test::TempFile few(box_gltf({0.0f, 0.001f, 100.0f}, {0, 1, 2}, 2), "few.gltf");
  EXPECT_EQ(read_gltf(few.path(), 0).frames, 100001u);  // 200 002 poses: within the bound
  const test::TempFile many(box_gltf({0.0f, 0.001f, 100.0f}, {0, 1, 2}, 30), "many.gltf");
  const std::string error = read_error(many.path());
  EXPECT_NE(error.find("more than 20 objects over 100001 frames"), std::string::npos) << error;
}

// A NaN or an infinity in a binary buffer is no JSON error: Assimp hands it on as read.
// Keys the poses cannot be computed from are an error naming the node and the key, never
// poses of NaN in a report.
TEST(GltfReader, KeysThatAreNoPoseAreAnError) {
  const std::vector<float> times = {0.0f, 1.0f / 30, 2.0f / 30, 3.0f / 30};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const struct {
    const char* path;
    float bad;
    const char* expected;
  } cases[] = {
      {"translation", nan, "translation key 3 of 4 is not a finite number"},
      {"translation", -inf, "translation key 3 of 4 is not a finite number"},
      {"translation", 3e20f, "translation key 3 of 4 is beyond 1e12 (file units)"},
      {"rotation", nan, "rotation key 3 of 4 is not finite, expected a unit quaternion"},
      {"rotation", 0.0f, "rotation key 3 of 4 is zero, expected a unit quaternion"},
      {"scale", inf, "scale key 3 of 4 is not a finite number"},
      {"scale", 0.0f, "has a zero scale on frame 2"},
  };
  for (const auto& c : cases) {
    const float good = c.path == std::string("translation") ? 0.5f : 1.0f;
    const test::TempFile f(keyed_gltf(1, {{"", {0}, times, {good, good, c.bad, good}, c.path}}),
                           "box.gltf");
    const std::string error = read_error(f.path());
    EXPECT_NE(error.find("node 'Box'"), std::string::npos)
        << c.path << " " << c.bad << ": " << error;
    EXPECT_NE(error.find(c.expected), std::string::npos) << error;
  }
  // Keys out of time order (glTF asks for increasing times; sampling searches them by time).
  const test::TempFile back(
      keyed_gltf(1, {{"", {0}, {0.0f, 2.0f / 30, 1.0f / 30, 3.0f / 30}, {0, 1, 2, 3}}}),
      "box.gltf");
  const std::string error = read_error(back.path());
  EXPECT_NE(error.find("node 'Box': translation key 3 of 4 comes before the "
                       "key before it, expected keys in time order"),
            std::string::npos)
      << error;
  // Rotations need not be unit: they are normalised (Blender writes them within rounding).
  const test::TempFile half(keyed_gltf(1, {{"", {0}, times, {1.0f, 0.5f, 2.0f, 1.0f}, "rotation"}}),
                            "box.gltf");
  const GltfTake take = read_gltf(half.path(), 0);
  ASSERT_EQ(take.frames, 4u);
  EXPECT_TRUE(take.objects[0].world[2].rotation.isIdentity(1e-12));
}

TEST(GltfReader, OneKeyIsNotAnAnimation) {
  const test::TempFile f(box_gltf({0.5f}, {1}), "box.gltf");
  const std::string error = read_error(f.path());
  EXPECT_NE(error.find("fewer than two key times"), std::string::npos) << error;
}

// A skinned body of six bones (Hips, Spine, Chest, Neck, Head under Hips, Leg under Hips),
// each weighting one vertex of its mesh, and beside it an animated cabinet with five drawers
// outside the skin: six parts, more than a small articulated prop has. The last drawer's mesh
// (the body's vertices, 1 x 5 x 0) hangs on a child node that is not animated, 0.3 along z.
std::string body_and_cabinet_gltf() {
  const std::vector<std::string> bones = {"Hips", "Spine", "Chest", "Neck", "Head", "Leg"};
  const int bone_parent[] = {-1, 0, 1, 2, 3, 0};
  std::vector<float> data = {0.0f, 1.0f / 24, 2.0f / 24};  // key times
  std::string accessors = R"({"bufferView":0,"componentType":5126,"count":3,"type":"SCALAR",)"
                          R"("min":[0],"max":[0.0833334]})";
  std::string views;
  std::string channels;
  std::string samplers;
  std::size_t offset = 12;
  int accessor = 1;
  const auto add_view = [&](std::size_t bytes) {
    views += R"(,{"buffer":0,"byteOffset":)" + std::to_string(offset) + R"(,"byteLength":)" +
             std::to_string(bytes) + "}";
    offset += bytes;
  };
  // Translation keys of nodes 1 (Hips) and 7 to 12 (the cabinet and its drawers).
  for (const int node : {1, 7, 8, 9, 10, 11, 12}) {
    for (int k = 0; k < 3; ++k) {
      data.insert(data.end(), {0.1f * static_cast<float>(k * node), 0.5f, 0.0f});
    }
    add_view(36);
    accessors += R"(,{"bufferView":)" + std::to_string(accessor) +
                 R"(,"componentType":5126,"count":3,"type":"VEC3"})";
    const std::string sampler = std::to_string(accessor - 1);
    channels += std::string(channels.empty() ? "" : ",") + R"({"sampler":)" + sampler +
                R"(,"target":{"node":)" + std::to_string(node) + R"(,"path":"translation"}})";
    samplers += std::string(samplers.empty() ? "" : ",") + R"({"input":0,"output":)" +
                std::to_string(accessor) + "}";
    ++accessor;
  }
  // The mesh: six vertices, vertex k weighted 1 to joint k.
  const int positions = accessor++;
  for (int k = 0; k < 6; ++k) {
    data.insert(data.end(), {static_cast<float>(k % 2), static_cast<float>(k), 0.0f});
  }
  add_view(72);
  accessors += R"(,{"bufferView":)" + std::to_string(positions) +
               R"(,"componentType":5126,"count":6,"type":"VEC3","min":[0,0,0],"max":[1,5,0]})";
  const int weights = accessor++;
  for (int k = 0; k < 6; ++k) {
    data.insert(data.end(), {1.0f, 0.0f, 0.0f, 0.0f});
  }
  add_view(96);
  accessors += R"(,{"bufferView":)" + std::to_string(weights) +
               R"(,"componentType":5126,"count":6,"type":"VEC4"})";
  const int joints = accessor++;
  for (int k = 0; k < 6; ++k) {  // four unsigned bytes per vertex, in one float's bytes
    const unsigned char j[4] = {static_cast<unsigned char>(k), 0, 0, 0};
    float f = 0.0f;
    std::memcpy(&f, j, sizeof f);
    data.push_back(f);
  }
  add_view(24);
  accessors += R"(,{"bufferView":)" + std::to_string(joints) +
               R"(,"componentType":5121,"count":6,"type":"VEC4"})";
  const int inverse_binds = accessor++;  // identities
  for (int k = 0; k < 6; ++k) {
    for (int i = 0; i < 16; ++i) {
      data.push_back(i % 5 == 0 ? 1.0f : 0.0f);
    }
  }
  add_view(384);
  accessors += R"(,{"bufferView":)" + std::to_string(inverse_binds) +
               R"(,"componentType":5126,"count":6,"type":"MAT4"})";
  std::string nodes = R"({"name":"Body","mesh":0,"skin":0})";
  for (std::size_t b = 0; b < bones.size(); ++b) {
    std::string children;
    for (std::size_t c = 0; c < bones.size(); ++c) {
      if (bone_parent[c] == static_cast<int>(b)) {
        children += std::string(children.empty() ? "" : ",") + std::to_string(c + 1);
      }
    }
    nodes += R"(,{"name":")" + bones[b] + R"(")" +
             (children.empty() ? "" : R"(,"children":[)" + children + "]") + "}";
  }
  nodes += R"(,{"name":"Cabinet","children":[8,9,10,11,12]})";
  for (int d = 1; d <= 4; ++d) {
    nodes += R"(,{"name":"Drawer)" + std::to_string(d) + R"("})";
  }
  nodes += R"(,{"name":"Drawer5","children":[13]},{"name":"Handle","mesh":1,)"
           R"("translation":[0,0,0.3]})";
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1,7]}],"nodes":[)" + nodes +
         R"(],"skins":[{"joints":[1,2,3,4,5,6],"skeleton":1,"inverseBindMatrices":)" +
         std::to_string(inverse_binds) + R"(}],)" +
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":)" + std::to_string(positions) +
         R"(,"WEIGHTS_0":)" + std::to_string(weights) + R"(,"JOINTS_0":)" + std::to_string(joints) +
         R"(}}]},{"primitives":[{"attributes":{"POSITION":)" + std::to_string(positions) +
         R"(}}]}],)" + R"("buffers":[{"byteLength":)" + std::to_string(data.size() * 4) +
         R"(,"uri":"data:application/octet-stream;base64,)" + base64(data) +
         R"("}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":12})" + views +
         R"(],"accessors":[)" + accessors + R"(],"animations":[{"channels":[)" + channels +
         R"(],"samplers":[)" + samplers + "]}]}";
}

// A glTF file of `nodes` (JSON, the first the scene's root; `extra`, top-level members and a
// comma; mesh 0 is a triangle spanning the
// unit cube, from (0, 0, 0) to (1, 1, 1)) and one animation keyed at 0, 1/30 and 2/30 s: per
// channel, its node, path and three keys (3 or 4 floats each).
struct NodeChannel {
  int node = 0;
  std::string path;
  std::vector<std::vector<float>> keys;
};
std::string nodes_gltf(const std::string& nodes, const std::vector<NodeChannel>& channels,
                       const std::string& extra = {}) {
  std::vector<float> data = {0.0f, 1.0f / 30, 2.0f / 30, 0, 0, 0, 1, 1, 1, 1, 0, 0};
  std::string views = R"({"buffer":0,"byteOffset":0,"byteLength":12},)"
                      R"({"buffer":0,"byteOffset":12,"byteLength":36})";
  std::string accessors =
      R"({"bufferView":0,"componentType":5126,"count":3,"type":"SCALAR","min":[0],)"
      R"("max":[0.0666667]},{"bufferView":1,"componentType":5126,"count":3,"type":"VEC3",)"
      R"("min":[0,0,0],"max":[1,1,1]})";
  std::string targets, samplers;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const std::size_t offset = data.size() * 4;
    for (const std::vector<float>& key : channels[c].keys) {
      data.insert(data.end(), key.begin(), key.end());
    }
    const std::size_t width = channels[c].keys.front().size();
    views += R"(,{"buffer":0,"byteOffset":)" + std::to_string(offset) + R"(,"byteLength":)" +
             std::to_string(12 * width) + "}";
    accessors += R"(,{"bufferView":)" + std::to_string(c + 2) +
                 R"(,"componentType":5126,"count":3,"type":"VEC)" + std::to_string(width) + R"("})";
    const std::string sep = c ? "," : "";
    targets += sep + R"({"sampler":)" + std::to_string(c) + R"(,"target":{"node":)" +
               std::to_string(channels[c].node) + R"(,"path":")" + channels[c].path + R"("}})";
    samplers += sep + R"({"input":0,"output":)" + std::to_string(c + 2) + "}";
  }
  return R"({"asset":{"version":"2.0"},)" + extra +
         R"("scene":0,"scenes":[{"nodes":[0]}],"nodes":[)" + nodes +
         R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":1}}]}],"buffers":[{)" +
         R"("byteLength":)" + std::to_string(data.size() * 4) +
         R"(,"uri":"data:application/octet-stream;base64,)" + base64(data) +
         R"("}],"bufferViews":[)" + views + R"(],"accessors":[)" + accessors +
         R"(],"animations":[{"channels":[)" + targets + R"(],"samplers":[)" + samplers + "]}]}";
}

// Turns about z by 0, 30 and 60 degrees, as glTF quaternions (x, y, z, w).
std::vector<std::vector<float>> turns_about_z() {
  std::vector<std::vector<float>> keys;
  for (const double degrees : {0.0, 30.0, 60.0}) {
    const double half = degrees * 3.14159265358979323846 / 360.0;
    keys.push_back(
        {0.0f, 0.0f, static_cast<float>(std::sin(half)), static_cast<float>(std::cos(half))});
  }
  return keys;
}

// A box mesh stretched to its size by a non-uniform scale that stays the same is rigid: its
// pose is the keyed rotation and its zone is the stretched cube. A stretch that changes (an
// animated non-uniform scale, or a child turning inside a stretched node, which shears it)
// is no rigid motion: an error naming the node and the frame.
TEST(GltfReader, ANodeStretchedTheSameOnEveryFrameIsRigid) {
  const test::TempFile box(nodes_gltf(R"({"name":"Box","mesh":0,"scale":[2,1,0.5]})",
                                      {{0, "rotation", turns_about_z()}}),
                           "stretched_box.gltf");
  const GltfTake take = read_gltf(box.path(), 0);
  ASSERT_EQ(take.frames, 3u);
  ASSERT_EQ(take.objects.size(), 1u);
  const Object& o = take.objects[0];
  for (std::size_t f = 0; f < 3; ++f) {
    const double angle = 30.0 * static_cast<double>(f) * 3.14159265358979323846 / 180.0;
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_TRUE(o.world[f].rotation.isApprox(turn, 1e-6)) << f << "\n" << o.world[f].rotation;
    EXPECT_NEAR(
        (o.world[f].rotation.transpose() * o.world[f].rotation - Eigen::Matrix3d::Identity())
            .norm(),
        0.0, 1e-12);
  }
  ASSERT_EQ(o.zone.size(), 9u);  // the origin and the cube's eight corners
  Eigen::Vector3d lo = o.zone[1], hi = o.zone[1];
  for (std::size_t k = 1; k < o.zone.size(); ++k) {
    lo = lo.cwiseMin(o.zone[k]);
    hi = hi.cwiseMax(o.zone[k]);
  }
  EXPECT_TRUE(lo.isZero(1e-9)) << lo.transpose();
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(2, 1, 0.5), 1e-9)) << hi.transpose();

  const test::TempFile growing(
      nodes_gltf(R"({"name":"Box","mesh":0})", {{0, "scale", {{2, 1, 1}, {2, 1, 1}, {3, 1, 1}}}}),
      "growing_box.gltf");
  const test::TempFile sheared(
      nodes_gltf(R"({"name":"Base","scale":[2,1,1],"children":[1]},{"name":"Lid","mesh":0})",
                 {{1, "rotation", turns_about_z()}}),
      "sheared_lid.gltf");
  for (const test::TempFile* f : {&growing, &sheared}) {
    const std::string error = read_error(f->path());
    EXPECT_NE(error.find("changes its non-uniform scale on frame"), std::string::npos) << error;
  }
}

// A mirrored node (a negative scale, as a left shoe made from a right one) is rigid too: its
// pose a rotation, its zone the mirrored mesh, so that the pose carries the zone onto the
// file's own placement of the mesh; one that becomes or stops being mirrored is an error.
TEST(GltfReader, AMirroredNodeIsRigid) {
  for (const char* scale : {"[-2,1,0.5]", "[-1,-1,-1]"}) {
    SCOPED_TRACE(scale);
    const test::TempFile box(
        nodes_gltf(std::string(R"({"name":"Box","mesh":0,"scale":)") + scale + "}",
                   {{0, "rotation", turns_about_z()}}),
        "mirrored_box.gltf");
    const GltfTake take = read_gltf(box.path(), 0);
    ASSERT_EQ(take.objects.size(), 1u);
    const Object& o = take.objects[0];
    const Eigen::Vector3d stretch =
        scale[2] == '2' ? Eigen::Vector3d(-2, 1, 0.5) : Eigen::Vector3d(-1, -1, -1);
    for (std::size_t f = 0; f < 3; ++f) {
      EXPECT_NEAR(o.world[f].rotation.determinant(), 1.0, 1e-12);
      const double angle = 30.0 * static_cast<double>(f) * 3.14159265358979323846 / 180.0;
      const Eigen::Matrix3d turn =
          Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      // Every corner of the mesh, placed as the file places it, is a zone point carried there.
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        const Eigen::Vector3d placed = turn * stretch.cwiseProduct(corner);
        bool found = false;
        for (const Eigen::Vector3d& z : o.zone) {
          found = found || (o.world[f].apply(z) - placed).norm() < 1e-6;
        }
        EXPECT_TRUE(found) << "frame " << f << ", corner " << corner.transpose();
      }
    }
  }
  const test::TempFile flipping(
      nodes_gltf(R"({"name":"Box","mesh":0})", {{0, "scale", {{1, 1, 1}, {1, 1, 1}, {-1, 1, 1}}}}),
      "flipping_box.gltf");
  const std::string error = read_error(flipping.path());
  EXPECT_NE(
      error.find("node 'Box' becomes mirrored (a negative scale) on frame 2, expected rigid nodes"),
      std::string::npos)
      << error;
}

// Nodes of one name (two rigs with the same bone names): Assimp gives an animation's keys to
// a name, but the file's channels target nodes, so an animation targeting one node of the
// name moves that one (the second Box here, not the first, whose child carries a mesh up at
// z = 3). One animation targeting two nodes of a name cannot be told apart: an error, rather
// than both moved alike. Nodes sharing a name that no animation keys are no matter.
TEST(GltfReader, KeysOfANameSeveralNodesHaveGoToTheNodeTheyTarget) {
  const std::vector<std::vector<float>> path = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::string twins =
      R"({"name":"Root","children":[1,3]},{"name":"Box","children":[2]},)"
      R"({"name":"Lid","mesh":0,"translation":[0,0,3]},{"name":"Box","mesh":0})";
  const test::TempFile second(nodes_gltf(twins, {{3, "translation", path}}), "twins.gltf");
  const GltfTake take = read_gltf(second.path(), 0);
  ASSERT_EQ(take.objects.size(), 1u);
  EXPECT_EQ(take.objects[0].name, "Box");
  EXPECT_TRUE(take.objects[0].world[2].translation.isApprox(Eigen::Vector3d(2, 0, 0)));
  for (const Eigen::Vector3d& z : take.objects[0].zone) {
    EXPECT_LE(z.z(), 1.0 + 1e-9) << z.transpose();  // its own mesh, not the first Box's lid
  }
  const test::TempFile both(nodes_gltf(twins, {{1, "translation", path}, {3, "translation", path}}),
                            "both_twins.gltf");
  const std::string error = read_error(both.path());
  EXPECT_NE(error.find("2 nodes are named 'Box' and animation"), std::string::npos) << error;
  const test::TempFile still_twins(
      nodes_gltf(R"({"name":"Root","children":[1,2,3]},{"name":"Ball","mesh":0},)"
                 R"({"name":"Box","mesh":0},{"name":"Box","mesh":0})",
                 {{1, "translation", path}}),
      "still_twins.gltf");
  const GltfTake still = read_gltf(still_twins.path(), 0);
  ASSERT_EQ(still.objects.size(), 1u);
  EXPECT_EQ(still.objects[0].name, "Ball");
}

// A scene's camera and light are no objects, however they are keyed: only the box is a prop.
TEST(GltfReader, CamerasAndLightsAreNoObjects) {
  const std::vector<std::vector<float>> path = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const test::TempFile f(
      nodes_gltf(R"({"name":"Root","children":[1,2,3]},{"name":"Box","mesh":0},)"
                 R"({"name":"Cam","camera":0},)"
                 R"({"name":"Lamp","extensions":{"KHR_lights_punctual":{"light":0}}})",
                 {{1, "translation", path}, {2, "translation", path}, {3, "translation", path}},
                 R"("cameras":[{"type":"perspective","perspective":{"yfov":0.8,"znear":0.1}}],)"
                 R"("extensionsUsed":["KHR_lights_punctual"],)"
                 R"("extensions":{"KHR_lights_punctual":{"lights":[{"type":"point"}]}},)"),
      "scene.gltf");
  const GltfTake take = read_gltf(f.path(), 0);
  ASSERT_EQ(take.objects.size(), 1u);
  EXPECT_EQ(take.objects[0].name, "Box");
  EXPECT_TRUE(take.objects[0].world[2].translation.isApprox(Eigen::Vector3d(2, 0, 0)));
}

TEST(GltfReader, AnimatedNodesOutsideTheSkinsAreProps) {
  const test::TempFile f(body_and_cabinet_gltf(), "cabinet.gltf");
  const GltfTake take = read_gltf(f.path(), 0);
  ASSERT_EQ(take.frames, 3u);
  std::size_t props = 0;
  for (const Object& o : take.objects) {
    const bool cabinet = o.name == "Cabinet" || o.name.rfind("Drawer", 0) == 0;
    EXPECT_EQ(o.prop, cabinet) << o.name;
    EXPECT_EQ(o.prop_from_file, cabinet) << o.name;
    props += o.prop;
  }
  EXPECT_EQ(props, 6u);
  EXPECT_EQ(take.objects.size(), 12u);
  // The handle's mesh is in the last drawer's zone, in the drawer's coordinates.
  const Object& drawer = take.objects.back();
  ASSERT_EQ(drawer.name, "Drawer5");
  ASSERT_EQ(drawer.zone.size(), 9u);  // the origin and the mesh's eight corners
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(1, 5, 0.3), Eigen::Vector3d(1, 0, 0.3)}) {
    bool found = false;
    for (const Eigen::Vector3d& p : drawer.zone) {
      found = found || (p - corner).norm() < 1e-6;
    }
    EXPECT_TRUE(found) << corner.transpose();
  }
  EXPECT_EQ(take.objects[take.objects.size() - 2].zone.size(), 1u);  // Drawer4: no mesh
}

}  // namespace
}  // namespace stillpoint
