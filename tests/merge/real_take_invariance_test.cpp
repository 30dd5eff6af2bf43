// Invariance of detection on real takes (the synthetic ones are in scenario_test.cpp):
// - a rigid motion of the whole scene and a change of unit give the same constraints (kind,
//   object and frames), on the bundled CMU take;
// - a lower frame rate keeps how much of the take each foot segment is constrained against
//   the world, within a few percent: the same take sampled at a half and a quarter of its
//   rate (the bundled take at 120 fps; the GAMES-105 walk at 100 fps, skipped when
//   ../shared is absent). Exactly the same is not to be had: a quarter of the frames is other
//   data, with other samples of the creep and the roll of each stance;
// - a file that states twice its rate, read with its true rate given (LoadOptions::fps),
//   gives the constraints of the file that states it;
// - the markers of a C3D file written as TRC give the same constraints, geometry and all
//   (the shared gait walk and Vicon box, skipped when ../shared is absent);
// - with sweeps both ways (DetectionSettings::both_directions), the take played backward
//   gives the same constraints, mirrored in time, on the bundled take; forward only, it
//   does not (docs/detection.md, "Direction of time").

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "io/c3d_file.hpp"
#include "io/take_loader.hpp"
#include "io/trc_test_text.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

// Per object, the fraction of the take's frames covered by its constraints against the world.
std::vector<double> world_coverage(const Take& take, const Detection& d) {
  std::vector<std::vector<char>> covered(take.objects.size(), std::vector<char>(take.frames, 0));
  for (const Constraint& c : d.constraints) {
    if (!c.reference) {
      std::fill(covered[c.object].begin() + static_cast<long>(c.start),
                covered[c.object].begin() + static_cast<long>(c.end) + 1, 1);
    }
  }
  std::vector<double> out;
  for (const std::vector<char>& v : covered) {
    out.push_back(static_cast<double>(std::count(v.begin(), v.end(), 1)) /
                  static_cast<double>(take.frames));
  }
  return out;
}

// Every `k`-th frame of `take`, from frame 0, at 1/k of its rate.
Take every_kth_frame(const Take& take, std::size_t k) {
  Take out = take;
  out.fps = take.fps / static_cast<double>(k);
  out.frame_time = take.frame_time * static_cast<double>(k);
  out.frames = (take.frames + k - 1) / k;
  for (Object& o : out.objects) {
    std::vector<RigidTransform> world;
    for (std::size_t f = 0; f < o.world.size(); f += k) {
      world.push_back(o.world[f]);
    }
    o.world = std::move(world);
  }
  return out;
}

void expect_same_constraints(const Detection& a, const Detection& b, const char* what) {
  ASSERT_EQ(a.constraints.size(), b.constraints.size()) << what;
  for (std::size_t k = 0; k < a.constraints.size(); ++k) {
    const Constraint& x = a.constraints[k];
    const Constraint& y = b.constraints[k];
    EXPECT_EQ(x.object, y.object) << what << ", constraint " << k;
    EXPECT_EQ(x.kind, y.kind) << what << ", constraint " << k;
    EXPECT_EQ(x.start, y.start) << what << ", constraint " << k;
    EXPECT_EQ(x.end, y.end) << what << ", constraint " << k;
  }
}

TEST(RealTakeInvariance, RigidMotionAndUnitKeepTheConstraints) {
  const Take take = load_take({test::bundled_take()});
  const Detection d0 = detect_constraints(take, {});
  ASSERT_GT(d0.constraints.size(), 100u);

  Take moved = take;
  RigidTransform g;
  g.rotation = Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()).matrix();
  g.translation = Eigen::Vector3d(50.0, -10.0, 30.0);
  for (Object& o : moved.objects) {
    for (RigidTransform& w : o.world) {
      w = g * w;
    }
  }
  expect_same_constraints(d0, detect_constraints(moved, {}), "moved and turned");

  // The same take in another unit: 3 file units for every 100 of the original.
  Take rescaled = take;
  const double k = 100.0 / 3.0;
  rescaled.metres_per_unit = take.metres_per_unit / k;
  for (Object& o : rescaled.objects) {
    for (RigidTransform& w : o.world) {
      w.translation *= k;
    }
    for (Eigen::Vector3d& z : o.zone) {
      z *= k;
    }
  }
  expect_same_constraints(d0, detect_constraints(rescaled, {}), "another unit");
}

// The mean over foot segments of |coverage at 1/k of the rate - coverage at the full rate|
// stays within 0.06, and each within 0.15 (at the full rate the feet are covered 50 to 80 %).
void expect_frame_rate_keeps_foot_coverage(const Take& take) {
  const std::vector<double> full = world_coverage(take, detect_constraints(take, {}));
  for (std::size_t k : {2u, 4u}) {
    const Take lower = every_kth_frame(take, k);
    const std::vector<double> part = world_coverage(lower, detect_constraints(lower, {}));
    double sum = 0.0, worst = 0.0;
    std::size_t feet = 0;
    for (std::size_t o = 0; o < take.objects.size(); ++o) {
      if (test::is_foot_joint(take.objects[o].name)) {
        const double change = std::abs(part[o] - full[o]);
        sum += change;
        worst = std::max(worst, change);
        ++feet;
        EXPECT_LE(change, 0.15) << take.objects[o].name << " at 1/" << k
                                << " of the rate: " << full[o] << " then " << part[o];
      }
    }
    ASSERT_GE(feet, 4u);
    const double mean = sum / static_cast<double>(feet);
    std::printf("%s at 1/%zu of %.0f fps: foot coverage changes by %.3f on average, %.3f at most\n",
                take.files[0].substr(take.files[0].rfind('/') + 1).c_str(), k, take.fps, mean,
                worst);
    EXPECT_LE(mean, 0.06) << "at 1/" << k << " of the rate";
  }
}

// The take with its frames in reverse order.
Take played_backward(const Take& take) {
  Take out = take;
  for (Object& o : out.objects) {
    std::reverse(o.world.begin(), o.world.end());
    std::reverse(o.filled.begin(), o.filled.end());
  }
  return out;
}

// The constraints of `d` as (object, reference, kind, start, end), frames mirrored when
// `backward` (frame f of the reversed take is frame n - 1 - f), sorted.
std::vector<std::tuple<std::size_t, long long, int, std::size_t, std::size_t>> intervals(
    const Detection& d, std::size_t n, bool backward) {
  std::vector<std::tuple<std::size_t, long long, int, std::size_t, std::size_t>> out;
  for (const Constraint& c : d.constraints) {
    out.emplace_back(c.object, c.reference ? static_cast<long long>(*c.reference) : -1,
                     static_cast<int>(c.kind), backward ? n - 1 - c.end : c.start,
                     backward ? n - 1 - c.start : c.end);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RealTakeInvariance, BothWaysTheTakePlayedBackwardGivesTheSameConstraints) {
  const Take take = load_take({test::bundled_take()});
  const Take backward = played_backward(take);
  DetectionSettings both;
  both.both_directions = true;
  const Detection a = detect_constraints(take, both);
  const Detection b = detect_constraints(backward, both);
  EXPECT_EQ(intervals(a, take.frames, false), intervals(b, take.frames, true));
  // The same geometry too, but for rounding: the reversed take's fits sum the frames the
  // other way round.
  double worst_point = 0.0, worst_drift = 0.0;
  std::vector<const Constraint*> mirrored;
  for (const Constraint& c : b.constraints) {
    mirrored.push_back(&c);
  }
  for (const Constraint& c : a.constraints) {
    const auto it = std::find_if(mirrored.begin(), mirrored.end(), [&](const Constraint* m) {
      return m->object == c.object && m->reference == c.reference && m->kind == c.kind &&
             take.frames - 1 - m->end == c.start && take.frames - 1 - m->start == c.end;
    });
    ASSERT_NE(it, mirrored.end());
    worst_point = std::max(worst_point, ((*it)->point - c.point).norm());
    worst_drift = std::max(worst_drift, std::abs((*it)->max_drift - c.max_drift));
  }
  std::printf(
      "both ways, backward against forward: points within %.3g, drifts within %.3g "
      "file units\n",
      worst_point, worst_drift);
  // 1e-4 CMU units is 6 micrometres; a line's point along an axis the motion barely fixes
  // moves most (3.7e-6 units).
  EXPECT_LT(worst_point, 1e-4);
  EXPECT_LT(worst_drift, 1e-6);
  // Forward only, the greedy sweep finds other windows backward (a few frames apart).
  const Detection fa = detect_constraints(take, DetectionSettings{});
  const Detection fb = detect_constraints(backward, DetectionSettings{});
  EXPECT_NE(intervals(fa, take.frames, false), intervals(fb, take.frames, true));
  // And both ways finds every window of the sweep forward, or one that implies it.
  EXPECT_GE(a.constraints.size(), fa.constraints.size());
}

// Split at gaps, the gaps of the take played backward are the same frames, mirrored: both ways,
// the same constraints (the shared Vicon take, nine markers with gaps).
TEST(RealTakeInvariance, BothWaysAndSplitAtGapsTheTakePlayedBackwardGivesTheSameConstraints) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const Take take = load_take({dir + "/ezc3d_vicon_box_and_right_arm.c3d"});
  DetectionSettings settings;
  settings.both_directions = true;
  settings.split_at_gaps = true;
  const Detection a = detect_constraints(take, settings);
  const Detection b = detect_constraints(played_backward(take), settings);
  EXPECT_EQ(intervals(a, take.frames, false), intervals(b, take.frames, true));
  for (const Constraint& c : a.constraints) {
    EXPECT_EQ(interpolated_frames(take, c), 0u);
  }
}

TEST(RealTakeInvariance, FrameRateKeepsFootCoverageOfTheBundledTake) {
  expect_frame_rate_keeps_foot_coverage(load_take({test::bundled_take()}));
}

TEST(RealTakeInvariance, FrameRateKeepsFootCoverageOfTheGames105Walk) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  expect_frame_rate_keeps_foot_coverage(load_take({dir + "/games105_walk_and_turn_left.bvh"}));
}

// Converters write a wrong rate (cgspeed's 120 fps for a 60 fps capture): the bundled take
// stating 240 fps gives other constraints (every speed doubled), and with its 120 fps given,
// those of the bundled take.
TEST(RealTakeInvariance, AGivenRateUndoesAWrongOneInTheFile) {
  std::ifstream in(test::bundled_take(), std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("Frame Time: .0083333");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 20, "Frame Time: .0041667");
  const test::TempFile fast(text, "fast.bvh");
  const Detection d0 = detect_constraints(load_take({test::bundled_take()}), {});
  const Take stated = load_take({fast.path()});
  EXPECT_EQ(stated.fps, 240.0);
  const Detection wrong = detect_constraints(stated, {});
  EXPECT_NE(wrong.constraints.size(), d0.constraints.size());
  LoadOptions options;
  options.fps = 120.0;
  const Take given = load_take({fast.path()}, options);
  EXPECT_EQ(given.fps, 120.0);
  expect_same_constraints(d0, detect_constraints(given, {}), "its rate given");
}

// A C3D file's markers and the same markers in a TRC file (as converters write it: markers
// only, every coordinate to 17 digits) are one take: the same objects and constraints.
void expect_trc_gives_the_c3d_constraints(const std::string& c3d_path) {
  SCOPED_TRACE(c3d_path);
  const test::TempFile trc(test::trc_text(read_c3d(c3d_path)), "markers.trc");
  const Take a = load_take({c3d_path});
  const Take b = load_take({trc.path()});
  EXPECT_EQ(b.unit, a.unit);
  EXPECT_EQ(b.fps, a.fps);
  EXPECT_EQ(b.file_first_frame, a.file_first_frame);
  ASSERT_EQ(b.objects.size(), a.objects.size());
  for (std::size_t o = 0; o < a.objects.size(); ++o) {
    EXPECT_EQ(b.objects[o].name, a.objects[o].name);
    EXPECT_EQ(b.objects[o].prop, a.objects[o].prop);
  }
  const Detection da = detect_constraints(a, {});
  const Detection db = detect_constraints(b, {});
  ASSERT_GT(da.constraints.size(), 10u);
  expect_same_constraints(da, db, "as TRC");
  for (std::size_t k = 0; k < da.constraints.size() && k < db.constraints.size(); ++k) {
    EXPECT_EQ(db.constraints[k].reference, da.constraints[k].reference) << k;
    EXPECT_EQ(db.constraints[k].point, da.constraints[k].point) << k;
    EXPECT_EQ(db.constraints[k].max_drift, da.constraints[k].max_drift) << k;
  }
}

TEST(RealTakeInvariance, TrcMarkersGiveTheConstraintsOfTheirC3dFile) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  expect_trc_gives_the_c3d_constraints(dir + "/c3dorg_pyCGM2_CGM24_Walking01_events.c3d");
  expect_trc_gives_the_c3d_constraints(dir + "/ezc3d_vicon_box_and_right_arm.c3d");
}

}  // namespace
}  // namespace stillpoint
