// FBX takes end to end, through the stillpoint-gltf helper (Assimp), on small ASCII FBX 7.4
// files written here with known motion: a hand that carries a ball.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "io/detection_writer.hpp"
#include "io/html_report_writer.hpp"
#include "io/input_error.hpp"
#include "io/take_loader.hpp"
#include "io/take_summary_writer.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

constexpr long long kTicksPerSecond = 46186158000LL;  // FBX time unit

// One Model node of an FBX file: its parent (index, -1 for the scene), rest translation and,
// per frame, translation and rotation about Z (degrees; empty: not animated), and a mesh (a
// box of half-size `box` around the node, 0 for none). File units.
struct FbxNode {
  std::string name;
  int parent = -1;
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> translation;
  std::vector<double> z_rotation;
  double box = 0.0;
  double z_pre_rotation = 0.0;  // FBX PreRotation about Z, degrees: world = pre * local
  // FBX RotationPivot and ScalingPivot, file units: the node rotates about this point of its
  // parent's frame offset by its translation (local = T * Rp * R * Rp^-1).
  Eigen::Vector3d rotation_pivot = Eigen::Vector3d::Zero();
  std::size_t key_every = 1;  // its curves keyed on every this many frames, and the last
};

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) {
    out += (out.empty() ? "" : ",") + s;
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// An ASCII FBX 7.4 file of `nodes` keyed at `fps` (each on every key_every-th frame), with the
// given UnitScaleFactor (centimetres per unit) and UpAxis (0, 1, 2: X, Y, Z).
std::string ascii_fbx(const std::vector<FbxNode>& nodes, double fps, double unit_scale,
                      int up_axis) {
  std::ostringstream objects, connections;
  long long id = 1000;
  const long long stack = id++, layer = id++;
  objects << "\tAnimationStack: " << stack << ", \"AnimStack::Take 001\", \"\" {\n\t}\n"
          << "\tAnimationLayer: " << layer << ", \"AnimLayer::BaseLayer\", \"\" {\n\t}\n";
  connections << "\tC: \"OO\"," << layer << "," << stack << "\n";
  std::vector<long long> model_ids;
  for (const FbxNode& n : nodes) {
    const long long model = id++;
    model_ids.push_back(model);
    objects << "\tModel: " << model << ", \"Model::" << n.name << "\", \"Null\" {\n"
            << "\t\tVersion: 232\n\t\tProperties70:  {\n"
            << "\t\t\tP: \"Lcl Translation\", \"Lcl Translation\", \"\", \"A\","
            << number(n.rest.x()) << "," << number(n.rest.y()) << "," << number(n.rest.z()) << "\n";
    if (!n.rotation_pivot.isZero()) {
      for (const char* pivot : {"RotationPivot", "ScalingPivot"}) {
        objects << "\t\t\tP: \"" << pivot << "\", \"Vector3D\", \"Vector\", \"\","
                << number(n.rotation_pivot.x()) << "," << number(n.rotation_pivot.y()) << ","
                << number(n.rotation_pivot.z()) << "\n";
      }
    }
    if (n.z_pre_rotation != 0.0) {
      objects << "\t\t\tP: \"RotationActive\", \"bool\", \"\", \"\",1\n"
              << "\t\t\tP: \"PreRotation\", \"Vector3D\", \"Vector\", \"\",0,0,"
              << number(n.z_pre_rotation) << "\n";
    }
    objects << "\t\t}\n\t}\n";
    connections << "\tC: \"OO\"," << model << ","
                << (n.parent < 0 ? 0 : model_ids[static_cast<std::size_t>(n.parent)]) << "\n";
    if (n.box > 0.0) {
      const long long geometry = id++;
      std::vector<std::string> v;
      for (int c = 0; c < 8; ++c) {
        for (int k = 0; k < 3; ++k) {
          v.push_back(number(((c >> k) & 1) ? n.box : -n.box));
        }
      }
      // Two triangles per face would do; four suffice for a mesh with the box's extent.
      const std::vector<std::string> faces = {"0", "1", "-4", "4", "5", "-8",
                                              "0", "2", "-7", "1", "3", "-8"};
      objects << "\tGeometry: " << geometry << ", \"Geometry::\", \"Mesh\" {\n"
              << "\t\tVertices: *24 {\n\t\t\ta: " << joined(v) << "\n\t\t}\n"
              << "\t\tPolygonVertexIndex: *12 {\n\t\t\ta: " << joined(faces) << "\n\t\t}\n"
              << "\t\tGeometryVersion: 124\n\t}\n";
      connections << "\tC: \"OO\"," << geometry << "," << model << "\n";
    }
    const auto curves = [&](const char* property, const char* short_name,
                            const std::vector<std::vector<double>>& channels) {
      const long long node = id++;
      objects << "\tAnimationCurveNode: " << node << ", \"AnimCurveNode::" << short_name
              << "\", \"\" {\n\t\tProperties70:  {\n";
      for (const char* axis : {"X", "Y", "Z"}) {
        objects << "\t\t\tP: \"d|" << axis << "\", \"Number\", \"\", \"A\",0\n";
      }
      objects << "\t\t}\n\t}\n";
      connections << "\tC: \"OO\"," << node << "," << layer << "\n"
                  << "\tC: \"OP\"," << node << "," << model << ", \"" << property << "\"\n";
      for (int axis = 0; axis < 3; ++axis) {
        const std::vector<double>& values = channels[static_cast<std::size_t>(axis)];
        std::vector<std::string> times, keys;
        for (std::size_t f = 0; f < values.size(); ++f) {
          if (f % n.key_every != 0 && f + 1 != values.size()) {
            continue;
          }
          times.push_back(std::to_string(static_cast<long long>(
              std::llround(static_cast<double>(f) * static_cast<double>(kTicksPerSecond) / fps))));
          keys.push_back(number(values[f]));
        }
        const long long curve = id++;
        const std::string count = std::to_string(times.size());
        objects << "\tAnimationCurve: " << curve << ", \"AnimCurve::\", \"\" {\n"
                << "\t\tDefault: 0\n\t\tKeyVer: 4009\n"
                << "\t\tKeyTime: *" << count << " {\n\t\t\ta: " << joined(times) << "\n\t\t}\n"
                << "\t\tKeyValueFloat: *" << count << " {\n\t\t\ta: " << joined(keys) << "\n\t\t}\n"
                << "\t\tKeyAttrFlags: *1 {\n\t\t\ta: 24836\n\t\t}\n"
                << "\t\tKeyAttrDataFloat: *4 {\n\t\t\ta: 0,0,255790911,0\n\t\t}\n"
                << "\t\tKeyAttrRefCount: *1 {\n\t\t\ta: " << count << "\n\t\t}\n\t}\n";
        connections << "\tC: \"OP\"," << curve << "," << node << ", \"d|"
                    << "XYZ"[axis] << "\"\n";
      }
    };
    if (!n.translation.empty()) {
      std::vector<std::vector<double>> c(3);
      for (const Eigen::Vector3d& t : n.translation) {
        for (int k = 0; k < 3; ++k) {
          c[static_cast<std::size_t>(k)].push_back(t[k]);
        }
      }
      curves("Lcl Translation", "T", c);
    }
    if (!n.z_rotation.empty()) {
      const std::vector<double> zero(n.z_rotation.size(), 0.0);
      curves("Lcl Rotation", "R", {zero, zero, n.z_rotation});
    }
  }
  std::ostringstream out;
  out << "; FBX 7.4.0 project file\n"
      << "FBXHeaderExtension:  {\n\tFBXHeaderVersion: 1003\n\tFBXVersion: 7400\n}\n"
      << "GlobalSettings:  {\n\tVersion: 1000\n\tProperties70:  {\n"
      << "\t\tP: \"UpAxis\", \"int\", \"Integer\", \"\"," << up_axis << "\n"
      << "\t\tP: \"UpAxisSign\", \"int\", \"Integer\", \"\",1\n"
      << "\t\tP: \"UnitScaleFactor\", \"double\", \"Number\", \"\"," << number(unit_scale) << "\n"
      << "\t}\n}\n"
      << "Objects:  {\n"
      << objects.str() << "}\n"
      << "Connections:  {\n"
      << connections.str() << "}\n";
  return out.str();
}

// A hand that rests for 15 frames, carries a ball 60 cm in 30 frames while turning it 30
// degrees about the vertical, and leaves it there, moving up; 61 frames at 30 fps, in cm.
// The ball hangs 8 cm below the hand's origin while carried.
struct Carry {
  std::vector<FbxNode> nodes;
  Eigen::Vector3d ball_at_frame_30 = Eigen::Vector3d::Zero();
};

Carry carry() {
  const std::size_t frames = 61;
  FbxNode hand{"Hand", -1, {0, 100, 0}, {}, {}, 0.0};
  FbxNode finger{"Finger", 0, {0, -3, 9}, {}, {}, 0.0};
  FbxNode ball{"Ball", -1, {0, 92, 0}, {}, {}, 5.0};
  Carry out;
  for (std::size_t f = 0; f < frames; ++f) {
    const double k = std::clamp(static_cast<double>(f) - 14.0, 0.0, 30.0);  // carried frames
    const double lift = f > 44 ? 2.0 * static_cast<double>(f - 44) : 0.0;
    const double turn = k;  // degrees
    hand.translation.push_back({2.0 * k, 100.0 + lift, 0.0});
    finger.translation.push_back(finger.rest);  // keyed, so an object of its own
    hand.z_rotation.push_back(turn);
    // Ball = hand pose * (0, -8, 0), rotated with it.
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(turn * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d b = Eigen::Vector3d(2.0 * k, 100.0, 0.0) + r * Eigen::Vector3d(0, -8, 0);
    ball.translation.push_back(b);
    ball.z_rotation.push_back(turn);
    if (f == 30) {
      out.ball_at_frame_30 = b;
    }
  }
  out.nodes = {hand, finger, ball};
  return out;
}

TEST(FbxReader, ReadsFramesUnitUpAxisAndPoses) {
  const Carry c = carry();
  const test::TempFile file(ascii_fbx(c.nodes, 30.0, 1.0, 1), "carry.fbx");
  const Take take = load_take({file.path()});
  EXPECT_EQ(take.frames, 61u);
  EXPECT_DOUBLE_EQ(take.fps, 30.0);
  EXPECT_EQ(take.unit, Unit::cm);
  EXPECT_FALSE(take.unit_guessed);
  EXPECT_EQ(take.up, Eigen::Vector3d::UnitY());
  const std::optional<std::size_t> ball = find_object(take, "Ball");
  ASSERT_TRUE(ball);
  EXPECT_TRUE(take.objects[*ball].prop);
  EXPECT_LE((take.objects[*ball].world[30].translation - c.ball_at_frame_30).norm(), 1e-4);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(16.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LE((take.objects[*ball].world[30].rotation - turn).norm(), 1e-6);
  // The finger rides on the hand: its world position is the hand's pose applied to its offset.
  const std::optional<std::size_t> hand = find_object(take, "Hand");
  const std::optional<std::size_t> finger = find_object(take, "Finger");
  ASSERT_TRUE(hand && finger);
  EXPECT_EQ(take.objects[*finger].parent, hand);
  EXPECT_LE((take.objects[*finger].world[40].translation -
             take.objects[*hand].world[40].apply(Eigen::Vector3d(0, -3, 9)))
                .norm(),
            1e-4);
}

// A bone's PreRotation (Mixamo's bones have them) comes before its keyed rotation.
TEST(FbxReader, PreRotationsAreBakedIntoTheNodes) {
  Carry c = carry();
  c.nodes[0].z_pre_rotation = 90.0;
  const test::TempFile file(ascii_fbx(c.nodes, 30.0, 1.0, 1), "pre.fbx");
  const Take take = load_take({file.path()});
  const std::optional<std::size_t> hand = find_object(take, "Hand");
  ASSERT_TRUE(hand);
  const Eigen::Matrix3d expected =
      Eigen::AngleAxisd((90.0 + 16.0) * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LE((take.objects[*hand].world[30].rotation - expected).norm(), 1e-6);
  EXPECT_EQ(take.objects.size(), 3u);  // Assimp's helper nodes for the chain are no objects
  EXPECT_EQ(take.objects[*hand].name, "Hand");
}

// A rotation pivot (3ds Max and Maya write them): the hand turns about a point 10 units above
// its origin, so its origin swings. Assimp splits the node into a chain of helper nodes and
// puts the keys on two of them (Hand_$AssimpFbx$_Translation and _Rotation), none on Hand.
// The world pose is FBX's T * Rp * Rpre * R * Rp^-1, on every frame.
TEST(FbxReader, RotationPivotsMoveTheNodeAsFbxDefinesThem) {
  for (const bool pre : {false, true}) {
    Carry c = carry();
    c.nodes[0].rotation_pivot = {0.0, 10.0, 0.0};
    c.nodes[0].z_pre_rotation = pre ? 90.0 : 0.0;
    const test::TempFile file(ascii_fbx(c.nodes, 30.0, 1.0, 1), "pivot.fbx");
    const Take take = load_take({file.path()});
    const std::optional<std::size_t> hand = find_object(take, "Hand");
    ASSERT_TRUE(hand);
    EXPECT_EQ(take.objects.size(), 3u) << pre;  // the helper nodes are no objects
    const Eigen::Vector3d pivot(0.0, 10.0, 0.0);
    for (std::size_t f = 0; f < take.frames; f += 10) {
      const double turn = c.nodes[0].z_rotation[f] + (pre ? 90.0 : 0.0);
      const Eigen::Matrix3d r =
          Eigen::AngleAxisd(turn * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Vector3d origin = c.nodes[0].translation[f] + pivot - r * pivot;
      EXPECT_LE((take.objects[*hand].world[f].translation - origin).norm(), 1e-4) << pre << f;
      EXPECT_LE((take.objects[*hand].world[f].rotation - r).norm(), 1e-6) << pre << f;
    }
  }
}

TEST(FbxReader, UnitScaleFactorAndUpAxisDecide) {
  const Carry c = carry();
  const test::TempFile metres(ascii_fbx(c.nodes, 30.0, 100.0, 1), "m.fbx");
  EXPECT_EQ(load_take({metres.path()}).unit, Unit::m);
  const test::TempFile inches(ascii_fbx(c.nodes, 30.0, 2.54, 1), "in.fbx");
  EXPECT_EQ(load_take({inches.path()}).unit, Unit::in);
  const test::TempFile z_up(ascii_fbx(c.nodes, 30.0, 1.0, 2), "z.fbx");
  EXPECT_EQ(load_take({z_up.path()}).up, Eigen::Vector3d::UnitZ());
  const test::TempFile odd(ascii_fbx(c.nodes, 30.0, 3.0, 1), "odd.fbx");
  LoadOptions given;
  given.unit = Unit::mm;
  EXPECT_EQ(load_take({odd.path()}, given).unit, Unit::mm);
  try {
    load_take({odd.path()});
    ADD_FAILURE() << "a UnitScaleFactor of 3 cm is no unit";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("odd.fbx: its unit (FBX UnitScaleFactor 3"),
              std::string::npos)
        << e.what();
  }
}

// A root keyed without ever moving, with no mesh, above the hand (an armature node) is a
// container, not an object; the finger, keyed as still, stays one: it has the hand above it;
// so does a still root whose mesh is on a child node.
TEST(FbxReader, AStillRootAboveTheObjectsIsAContainer) {
  const Carry c = carry();
  FbxNode rig{"Rig", -1, {0, 0, 0}, {}, {}, 0.0};
  FbxNode hand = c.nodes[0];
  FbxNode finger = c.nodes[1];
  FbxNode nail{"Nail", 2, {0, 0, 2}, {}, {}, 0.0};
  for (std::size_t f = 0; f < hand.translation.size(); ++f) {
    rig.translation.push_back(rig.rest);
    nail.translation.push_back({0.0, 0.0, 2.0 + 0.01 * static_cast<double>(f)});
  }
  hand.parent = 0;
  finger.parent = 1;
  const test::TempFile file(ascii_fbx({rig, hand, finger, nail, c.nodes[2]}, 30.0, 1.0, 1),
                            "rig.fbx");
  const Take take = load_take({file.path()});
  EXPECT_FALSE(find_object(take, "Rig"));
  const std::optional<std::size_t> h = find_object(take, "Hand");
  const std::optional<std::size_t> f = find_object(take, "Finger");
  const std::optional<std::size_t> n = find_object(take, "Nail");
  ASSERT_TRUE(h && f && n);
  EXPECT_FALSE(take.objects[*h].parent);
  EXPECT_EQ(take.objects[*f].parent, h);
  EXPECT_EQ(take.objects[*n].parent, f);
  EXPECT_EQ(take.objects.size(), 4u);  // and the ball
  // A cabinet that never moves, its mesh on a child node that is not keyed, and a drawer
  // that slides out of it: the cabinet is an object (its mesh is its zone), not a container.
  FbxNode cabinet{"Cabinet", -1, {200, 0, 0}, {}, {}, 0.0};
  FbxNode body{"CabinetBody", 0, {0, 50, 0}, {}, {}, 40.0};
  FbxNode drawer{"Drawer", 0, {0, 60, 0}, {}, {}, 10.0};
  for (std::size_t f = 0; f < hand.translation.size(); ++f) {
    cabinet.translation.push_back(cabinet.rest);
    drawer.translation.push_back({0.0, 60.0, 0.5 * static_cast<double>(f)});
  }
  const test::TempFile with_cabinet(ascii_fbx({cabinet, body, drawer}, 30.0, 1.0, 1),
                                    "cabinet.fbx");
  const Take furniture = load_take({with_cabinet.path()});
  const std::optional<std::size_t> cab = find_object(furniture, "Cabinet");
  ASSERT_TRUE(cab);
  EXPECT_GT(furniture.objects[*cab].zone.size(), 1u);
  EXPECT_FALSE(find_object(furniture, "CabinetBody"));  // not keyed: part of the cabinet
  EXPECT_EQ(furniture.objects.size(), 2u);
}

TEST(FbxReader, TheCarriedBallIsStillAgainstTheHand) {
  const Carry c = carry();
  const test::TempFile file(ascii_fbx(c.nodes, 30.0, 1.0, 1), "carry.fbx");
  const Take take = load_take({file.path()});
  const std::optional<std::size_t> hand = find_object(take, "Hand");
  const std::optional<std::size_t> ball = find_object(take, "Ball");
  ASSERT_TRUE(hand && ball);
  DetectionSettings settings;
  settings.references = {"all"};
  const Detection d = detect_constraints(take, settings);
  bool carried = false;
  for (const Constraint& k : d.constraints) {
    const bool pair =
        (k.object == *ball && k.reference == hand) || (k.object == *hand && k.reference == ball);
    if (pair && k.kind == ConstraintKind::rigid && k.start <= 15 && k.end >= 44) {
      carried = true;
    }
  }
  EXPECT_TRUE(carried);
}

// A ball keyed on every third frame beside a hand keyed on every one: Assimp joins the ball's
// keys by straight lines, and the reports say so; a file keyed on every frame says nothing.
TEST(FbxReader, ChannelsThatSkipFramesBetweenKeysAreReported) {
  Carry c = carry();
  const test::TempFile baked(ascii_fbx(c.nodes, 30.0, 1.0, 1), "baked.fbx");
  EXPECT_TRUE(load_take({baked.path()}).sparse_keys.empty());
  c.nodes[2].key_every = 3;
  const test::TempFile file(ascii_fbx(c.nodes, 30.0, 1.0, 1), "sparse.fbx");
  const Take take = load_take({file.path()});
  EXPECT_EQ(take.frames, 61u);
  ASSERT_EQ(take.sparse_keys.size(), 1u);
  EXPECT_EQ(take.sparse_keys[0].file, 0u);
  // The hand's and the ball's translation and rotation move (the finger's is constant); the
  // ball's two skip frames.
  EXPECT_EQ(take.sparse_keys[0].channels, 4u);
  EXPECT_EQ(take.sparse_keys[0].sparse, 2u);
  const Detection d = detect_constraints(take, DetectionSettings{});
  const DetectionCounts counts{d.pairs, d.elementary, {}};
  std::ostringstream text, json, info;
  write_detection_text(text, take, DetectionSettings{}, d.constraints, counts);
  EXPECT_NE(text.str().find("\nkeys      " + file.path() +
                            ": 2 of 4 moving channels skip frames between keys: read linearly"),
            std::string::npos)
      << text.str();
  write_detection_json(json, take, DetectionSettings{}, d.constraints, counts);
  const nlohmann::json j = nlohmann::json::parse(json.str());
  ASSERT_EQ(j["take"]["sparse_keys"].size(), 1u);
  EXPECT_EQ(j["take"]["sparse_keys"][0]["file"], file.path());
  EXPECT_EQ(j["take"]["sparse_keys"][0]["channels"], 4);
  EXPECT_EQ(j["take"]["sparse_keys"][0]["sparse"], 2);
  write_take_summary_text(info, take);
  EXPECT_NE(info.str().find("\nkeys:     " + file.path() + ": 2 of 4"), std::string::npos)
      << info.str();
  std::ostringstream html;
  write_html_report(html, take, DetectionSettings{}, d.constraints, counts);
  EXPECT_NE(html.str().find("<tr><th>keys</th><td>" + file.path() + ": 2 of 4"), std::string::npos);
}

}  // namespace
}  // namespace stillpoint
