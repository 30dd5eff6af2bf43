// libFuzzer target: detection on motion driven by the input, built in memory (no file).
//
// A take of a three-segment chain (a root with six degrees of freedom, two hinged children)
// and a prop, 0.01 m per unit at 100 fps, whose poses the input's bytes drive a frame at a
// time: a byte with its high bit set holds the whole pose (exact repeats: zero motion, zero
// variance), others turn one joint or move one root by a quantised step (exact small angles,
// repeated axes, motion along one line). Every pair is examined (`--references all`), with
// sweeps both ways (`--both-directions`) when the input's length is odd, and split at gaps
// (`--split-at-gaps`) when half its length is: bytes 14 and 15 mark the prop's and the lower
// segment's pose filled in on their frame.
// Checked beyond the sanitizers': the same constraints, to the bit, on one and on two
// threads; every constraint within the take, at least the minimum duration long (half at its
// ends, and beside a gap when split at gaps), on no filled frame when split at gaps, its drift
// within the drift tolerance, a line's directions unit vectors.
//
// Built with -DSTILLPOINT_FUZZ=ON and clang (tests/fuzz/README.md).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <Eigen/Geometry>

#include "kernel/take.hpp"
#include "merge/detect_constraints.hpp"

namespace {

using stillpoint::Constraint;
using stillpoint::Detection;
using stillpoint::RigidTransform;

[[noreturn]] void fail(const char* what, const Constraint& c) {
  std::fprintf(stderr, "%s: object %zu, reference %zd, kind %d, frames %zu-%zu, drift %.17g\n",
               what, c.object, c.reference ? static_cast<std::ptrdiff_t>(*c.reference) : -1,
               static_cast<int>(c.kind), c.start, c.end, c.max_drift);
  std::abort();
}

bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

bool same(const Constraint& a, const Constraint& b) {
  return a.object == b.object && a.reference == b.reference && a.kind == b.kind &&
         a.start == b.start && a.end == b.end && same_bits(a.point, b.point) &&
         same_bits(a.direction, b.direction) && same_bits(a.local_point, b.local_point) &&
         same_bits(a.local_direction, b.local_direction) &&
         std::memcmp(&a.max_drift, &b.max_drift, sizeof(double)) == 0;
}

stillpoint::Take take_from(const std::uint8_t* data, std::size_t size) {
  stillpoint::Take take;
  take.files = {"fuzz"};
  take.frame_time = 0.01;
  take.fps = 100.0;
  take.unit = stillpoint::Unit::cm;
  take.metres_per_unit = 0.01;
  take.frames = std::max<std::size_t>(2, std::min<std::size_t>(size, 400));
  const char* names[] = {"Hips", "Knee", "Ankle", "Ball"};
  for (int k = 0; k < 4; ++k) {
    stillpoint::Object o;
    o.name = names[k];
    if (k == 1 || k == 2) {
      o.parent = static_cast<std::size_t>(k - 1);
      o.fixed_offset = true;
    }
    o.prop = k == 3;
    o.zone = k == 3 ? std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero()}
                    : std::vector<Eigen::Vector3d>{Eigen::Vector3d::Zero(),
                                                   Eigen::Vector3d(0.0, -40.0, 0.0)};
    take.objects.push_back(o);
  }
  // Local state: root position (cm) and rotation (degrees about X, Y, Z), two hinge angles,
  // the ball's position.
  double root[6] = {0.0, 90.0, 0.0, 0.0, 0.0, 0.0};
  double hinge[2] = {0.0, 0.0};
  double ball[3] = {20.0, 10.0, 0.0};
  for (std::size_t f = 0; f < take.frames; ++f) {
    const std::uint8_t b = f < size ? data[f] : 0x80;
    if (!(b & 0x80)) {
      const int what = b & 0x0f;
      const double step = ((b >> 4) & 0x07) - 3.5;  // -3.5 .. 3.5
      if (what < 6) {
        root[what] += what < 3 ? step * 0.25 : step * 0.5;  // cm, degrees
      } else if (what < 8) {
        hinge[what - 6] += step * 2.0;  // degrees
      } else if (what < 11) {
        ball[what - 8] += step * 0.25;
      } else if (what < 14) {
        ball[what - 11] = root[what - 11] + 10.0;  // the ball to the hips: held still
      } else {
        // The ball's (14) or the ankle's (15) pose on this frame counts as filled in.
        std::vector<char>& filled = take.objects[what == 14 ? 3 : 2].filled;
        filled.resize(take.frames, 0);
        filled[f] = 1;
      }
    }
    RigidTransform hips;
    hips.translation = Eigen::Vector3d(root[0], root[1], root[2]);
    hips.rotation = (Eigen::AngleAxisd(root[5] * M_PI / 180.0, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(root[3] * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(root[4] * M_PI / 180.0, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
    RigidTransform knee_local, ankle_local;
    knee_local.translation = Eigen::Vector3d(0.0, -40.0, 0.0);
    knee_local.rotation =
        Eigen::AngleAxisd(hinge[0] * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    ankle_local.translation = Eigen::Vector3d(0.0, -40.0, 0.0);
    ankle_local.rotation =
        Eigen::AngleAxisd(hinge[1] * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    RigidTransform ball_pose;
    ball_pose.translation = Eigen::Vector3d(ball[0], ball[1], ball[2]);
    take.objects[0].world.push_back(hips);
    take.objects[1].world.push_back(hips * knee_local);
    take.objects[2].world.push_back(take.objects[1].world.back() * ankle_local);
    take.objects[3].world.push_back(ball_pose);
  }
  return take;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const stillpoint::Take take = take_from(data, size);
  stillpoint::DetectionSettings settings;
  settings.references = {"all"};
  settings.both_directions = size % 2 == 1;
  settings.split_at_gaps = size / 2 % 2 == 1;
  const Detection one = stillpoint::detect_constraints(take, settings, 1);
  const Detection two = stillpoint::detect_constraints(take, settings, 2);
  if (one.constraints.size() != two.constraints.size()) {
    std::fprintf(stderr, "%zu constraints on one thread, %zu on two\n", one.constraints.size(),
                 two.constraints.size());
    std::abort();
  }
  const stillpoint::PairTolerances& tol = one.tolerances;
  for (std::size_t k = 0; k < one.constraints.size(); ++k) {
    const Constraint& c = one.constraints[k];
    if (!same(c, two.constraints[k])) {
      fail("not the same on two threads", c);
    }
    if (!(c.start < c.end && c.end < take.frames && c.object < take.objects.size() &&
          (!c.reference || *c.reference < take.objects.size()))) {
      fail("outside the take", c);
    }
    if (settings.split_at_gaps && stillpoint::interpolated_frames(take, c) != 0) {
      fail("over a gap though split at gaps", c);
    }
    // Split at gaps, a filled frame beside it cuts it too.
    const auto filled = [&](std::size_t f) {
      return settings.split_at_gaps && (take.objects[c.object].filled_at(f) ||
                                        (c.reference && take.objects[*c.reference].filled_at(f)));
    };
    const bool cut =
        c.start == 0 || c.end + 1 == take.frames || filled(c.start - 1) || filled(c.end + 1);
    if (!(c.end - c.start >= tol.min_frames || (cut && 2 * (c.end - c.start) >= tol.min_frames))) {
      fail("shorter than the minimum duration", c);
    }
    if (!(c.max_drift >= 0.0 && c.max_drift <= tol.drift * (1.0 + 1e-12))) {
      fail("drift beyond the tolerance", c);
    }
    if (c.kind == stillpoint::ConstraintKind::line &&
        !(std::abs(c.direction.norm() - 1.0) < 1e-9 &&
          std::abs(c.local_direction.norm() - 1.0) < 1e-9)) {
      fail("a line's direction is not a unit vector", c);
    }
  }
  return 0;
}
