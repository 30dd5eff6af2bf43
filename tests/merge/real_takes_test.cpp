// Detection on the real takes of ../shared/data/mocap (skipped when absent):
// - every constraint really holds: its geometry, followed through the take by the test's
//   independent forward kinematics (tests/io/reference_fk.hpp), stays within its reported
//   max_drift and within 4 cm;
// - every obvious stance (ankle or toe joint slower than 0.1 m/s for at least 0.2 s) is
//   covered at least half by constraints on that foot's segments against the world.

#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "io/reference_fk.hpp"
#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"
#include "test_support.hpp"

namespace stillpoint {
namespace {

bool descends_from(const Take& take, std::size_t i, std::size_t ancestor) {
  for (std::optional<std::size_t> k = i; k; k = take.objects[*k].parent) {
    if (*k == ancestor) {
      return true;
    }
  }
  return false;
}

class RealTakes : public ::testing::TestWithParam<const char*> {};

TEST_P(RealTakes, ConstraintsHoldAndStancesAreCovered) {
  STILLPOINT_SHARED_MOCAP_DIR_OR_SKIP(dir);
  const std::string path = dir + "/" + GetParam();
  const Take take = load_take({path});
  const Detection d = detect_constraints(take, DetectionSettings{});
  const test::RefBvh ref = test::read_reference_bvh(path);
  const double mpu = take.metres_per_unit;

  // Independent world transforms of every joint on every frame.
  std::vector<std::vector<Eigen::Vector3d>> pos(take.frames);
  std::vector<std::vector<Eigen::Quaterniond>> rot(take.frames);
  for (std::size_t f = 0; f < take.frames; ++f) {
    pos[f] = ref.poses(f, rot[f]);
  }
  for (const Constraint& c : d.constraints) {
    ASSERT_FALSE(c.reference) << "default references are the world and props";
    std::vector<Eigen::Vector3d> witnesses{c.local_point};
    if (c.kind == ConstraintKind::line) {
      const double h = 0.1 / mpu;
      witnesses = {c.local_point - h * c.local_direction, c.local_point + h * c.local_direction};
    } else if (c.kind == ConstraintKind::rigid) {
      witnesses = take.objects[c.object].zone;
    }
    for (const Eigen::Vector3d& w : witnesses) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (std::size_t f = c.start; f <= c.end; ++f) {
        mean += pos[f][c.object] + rot[f][c.object] * w;
      }
      mean /= static_cast<double>(c.end - c.start + 1);
      for (std::size_t f = c.start; f <= c.end; ++f) {
        const double dev = (pos[f][c.object] + rot[f][c.object] * w - mean).norm();
        ASSERT_LE(dev, c.max_drift * (1 + 1e-9) + 1e-9)
            << take.objects[c.object].name << " " << kind_name(c.kind) << " " << c.start << "-"
            << c.end << " frame " << f;
        ASSERT_LE(dev * mpu, 0.04);
      }
    }
  }

  // Stances of every foot joint: runs of speed < 0.1 m/s lasting at least 0.2 s.
  std::size_t stances = 0;
  for (std::size_t j = 0; j < take.objects.size(); ++j) {
    if (!test::is_foot_joint(take.objects[j].name)) {
      continue;
    }
    // The foot's segments: the top-most foot joint of this chain and everything under it.
    std::size_t foot = j;
    while (take.objects[foot].parent &&
           test::is_foot_joint(take.objects[*take.objects[foot].parent].name)) {
      foot = *take.objects[foot].parent;
    }
    std::vector<bool> covered(take.frames, false);
    for (const Constraint& c : d.constraints) {
      if (!c.reference && descends_from(take, c.object, foot)) {
        std::fill(covered.begin() + static_cast<std::ptrdiff_t>(c.start),
                  covered.begin() + static_cast<std::ptrdiff_t>(c.end) + 1, true);
      }
    }
    std::size_t run_start = 0;
    for (std::size_t f = 0; f + 1 <= take.frames; ++f) {
      const bool slow =
          f + 1 < take.frames && (pos[f + 1][j] - pos[f][j]).norm() * mpu * take.fps < 0.1;
      if (slow) {
        continue;
      }
      // Frames run_start..f are slow steps' frames when the run is long enough.
      if (f > run_start && static_cast<double>(f - run_start) / take.fps >= 0.2) {
        ++stances;
        const auto n = std::count(covered.begin() + static_cast<std::ptrdiff_t>(run_start),
                                  covered.begin() + static_cast<std::ptrdiff_t>(f) + 1, true);
        EXPECT_GE(2 * static_cast<std::size_t>(n), f - run_start + 1)
            << take.objects[j].name << " stance " << run_start << "-" << f << " covered " << n;
      }
      run_start = f + 1;
    }
  }
  std::printf("%s: %zu constraints, %zu stances checked\n", GetParam(), d.constraints.size(),
              stances);
  RecordProperty("stances", static_cast<int>(stances));
  RecordProperty("constraints", static_cast<int>(d.constraints.size()));
}

INSTANTIATE_TEST_SUITE_P(
    Mocap, RealTakes,
    ::testing::Values("bandai1_walk_normal_001.bvh", "bandai2_walk-turn-left_normal_001.bvh",
                      "bandai2_run_normal_001.bvh", "bandai1_kick_normal_001.bvh",
                      "cmu3dsmax_131_01_start_walk_stop.bvh", "cmuiclone_002_03_run_jog.bvh",
                      "cmuiclone_005_02_dance_pirouette.bvh", "games105_walk_and_turn_left.bvh",
                      "games105_idle.bvh"),
    [](const auto& info) {
      std::string n = info.param;
      n = n.substr(0, n.find('.'));
      for (char& c : n) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
          c = '_';
        }
      }
      return n;
    });

}  // namespace
}  // namespace stillpoint
