#include "merge/interval_fit.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "kernel/exact_predicates.hpp"
#include "kernel/screw.hpp"
#include "kernel/symmetric_eigen3.hpp"

namespace stillpoint {
namespace {

constexpr double kFreeDirection = 1e-8;  // eigenvalue threshold, per frame

// A deterministic orientation of a line direction: largest component positive.
Eigen::Vector3d oriented(Eigen::Vector3d u) {
  int big = 0;
  u.cwiseAbs().maxCoeff(&big);
  return u[big] < 0 ? Eigen::Vector3d(-u) : u;
}

}  // namespace

IntervalFit::IntervalFit(const std::vector<RigidTransform>& poses, const Zone& zone,
                         double drift_tolerance, double floor, double creep)
    : poses_(poses), zone_(zone), drift_(drift_tolerance), floor_(floor), creep_(creep) {
  origin_ = poses.empty() ? Eigen::Vector3d::Zero() : poses.front().translation;
  sum_r_.reserve(poses.size() + 1);
  sum_t_.reserve(poses.size() + 1);
  sum_rt_.reserve(poses.size() + 1);
  sum_r_.push_back(Eigen::Matrix3d::Zero());
  sum_t_.push_back(Eigen::Vector3d::Zero());
  sum_rt_.push_back(Eigen::Vector3d::Zero());
  for (std::size_t j = 0; j < poses.size(); ++j) {
    const Eigen::Vector3d t = poses[j].translation - origin_;
    sum_r_.push_back(sum_r_[j] + poses[j].rotation);
    sum_t_.push_back(sum_t_[j] + t);
    sum_rt_.push_back(sum_rt_[j] + poses[j].rotation.transpose() * t);
  }
}

Eigen::Vector3d IntervalFit::mean_position(const Eigen::Vector3d& local, std::size_t s,
                                           std::size_t e) const {
  const double n = static_cast<double>(e - s + 1);
  return (sum_r_[e + 1] - sum_r_[s]) * local / n + (sum_t_[e + 1] - sum_t_[s]) / n + origin_;
}

IntervalFit::Geometry& IntervalFit::geometry(std::size_t s, std::size_t e) const {
  const auto [g, fresh] = geometry_cache_.find_or_insert(s, e);
  if (!fresh) {
    return g;
  }
  const double n = static_cast<double>(e - s + 1);
  const double free = kFreeDirection * n;
  const Eigen::Vector3d z = zone_.centre;
  if (e == s + 1) {
    // Two frames, in closed form: with Q = R_s^T R_e a rotation by theta about the unit axis
    // a (object coordinates), A = (1 - cos theta) (I - a a^T) and
    // b = (R_s - R_e)^T (t_s - t_e) / 2. The axis is the free direction; the other two share
    // the eigenvalue 1 - cos theta = 2 sin^2(theta / 2). Every start of a sweep's
    // window is a two-frame fit.
    const RigidTransform& m0 = poses_[s];
    const RigidTransform& m1 = poses_[e];
    RigidTransform q;
    q.rotation = m0.rotation.transpose() * m1.rotation;
    const Screw screw = screw_axis(q);
    const double lambda = 2.0 * screw.half_angle_sine * screw.half_angle_sine;
    g.point = z;
    if (screw.axis_defined && lambda > free) {
      const Eigen::Vector3d& a = screw.axis;
      const Eigen::Vector3d b =
          (m0.rotation - m1.rotation).transpose() * (m0.translation - m1.translation) / 2.0;
      const Eigen::Vector3d rhs = -b - lambda * (z - a * a.dot(z));
      g.point = z + (rhs - a * a.dot(rhs)) / lambda;
      g.line_point = g.point;
      g.line_direction = oriented(a);
    }
    return g;
  }
  const Eigen::Matrix3d sum_r = sum_r_[e + 1] - sum_r_[s];
  const Eigen::Vector3d sum_t = sum_t_[e + 1] - sum_t_[s];
  const Eigen::Vector3d sum_rt = sum_rt_[e + 1] - sum_rt_[s];
  const Eigen::Matrix3d a = n * Eigen::Matrix3d::Identity() - sum_r.transpose() * sum_r / n;
  const Eigen::Vector3d b = sum_rt - sum_r.transpose() * sum_t / n;
  // Closed form for 3x3 (the fits are on the hot path), accurate for the near-zero
  // eigenvalue of a hinge and the same bits on every CPU.
  const SymmetricEigen3 eig = symmetric_eigen3(a);
  const Eigen::Vector3d& lambda = eig.values;  // ascending
  const Eigen::Matrix3d& v = eig.vectors;
  const Eigen::Vector3d rhs = -b - a * z;
  // Along free directions (no rotation about them) the point stays at the zone centre.
  Eigen::Vector3d tail = Eigen::Vector3d::Zero();  // the contribution of eigenvectors 1, 2
  for (int k = 1; k < 3; ++k) {
    if (lambda[k] > free) {
      tail += v.col(k) * (v.col(k).dot(rhs) / lambda[k]);
    }
  }
  g.point = z + tail;
  if (lambda[0] > free) {
    g.point += v.col(0) * (v.col(0).dot(rhs) / lambda[0]);
  }
  if (lambda[1] > free) {  // otherwise too little rotation to know a line
    g.line_point = z + tail;
    g.line_direction = oriented(v.col(0));
  }
  return g;
}

std::optional<Candidate> IntervalFit::fit(ConstraintKind kind, std::size_t s, std::size_t e,
                                          bool in_zone) const {
  assert(s < e && e < poses_.size());
  Candidate c;
  c.kind = kind;
  c.start = s;
  c.end = e;
  if (kind == ConstraintKind::rigid) {
    c.witnesses.assign(zone_.points.begin(), zone_.points.end());
    with_means(c);
    return c;
  }
  const Geometry& g = geometry(s, e);
  if (kind == ConstraintKind::line) {
    if (!g.line_point) {
      return std::nullopt;
    }
    const Eigen::Vector3d& p = *g.line_point;
    const Eigen::Vector3d& u = g.line_direction;
    if (in_zone && !zone_meets_line(zone_, p, u)) {
      return std::nullopt;
    }
    c.local_point = p;
    c.local_direction = u;
    const double h = zone_.extent();
    c.witnesses = {p - h * u, p + h * u};
  } else {
    if (in_zone && !zone_contains(zone_, g.point)) {
      return std::nullopt;
    }
    c.local_point = g.point;
    c.witnesses = {g.point};
  }
  with_means(c);
  return c;
}

void IntervalFit::with_means(Candidate& c) const {
  c.means.clear();
  for (const Eigen::Vector3d& w : c.witnesses) {
    c.means.push_back(mean_position(w, c.start, c.end));
  }
}

double IntervalFit::drift(const Candidate& c, double cap) const {
  double worst = 0.0;
  for (std::size_t k = 0; k < c.witnesses.size(); ++k) {
    for (std::size_t j = c.start; j <= c.end; ++j) {
      worst = std::max(worst, (poses_[j].apply(c.witnesses[k]) - c.means[k]).norm());
      if (worst >= cap) {
        return worst;
      }
    }
  }
  return worst;
}

double IntervalFit::tolerance(ConstraintKind kind, std::size_t s, std::size_t e) const {
  if (kind == ConstraintKind::point) {
    return drift_;
  }
  Geometry& g = geometry(s, e);
  if (g.tolerance < 0.0) {
    // The best still point anywhere: how still anything of the object is over [s, e].
    const std::optional<Candidate> point = fit(ConstraintKind::point, s, e, false);
    // A point drifting drift_ / kDimensionRatio or more leaves the tolerance at drift_: its
    // drift is not needed beyond that (exactly so for a power-of-two ratio).
    static_assert(kDimensionRatio == 2.0);
    g.tolerance =
        point ? std::min(drift_, std::max(kDimensionRatio * drift(*point, drift_ / kDimensionRatio),
                                          floor_))
              : drift_;
  }
  return g.tolerance;
}

bool IntervalFit::holds(const Candidate& c, double limit) const {
  // Last frame first: a window the sweeps push too far fails mostly at its new end.
  for (std::size_t j = c.end + 1; j-- > c.start;) {
    if (!frame_holds(c, j, limit)) {
      return false;
    }
  }
  return true;
}

bool IntervalFit::frame_holds(const Candidate& c, std::size_t j, double limit) const {
  for (std::size_t k = 0; k < c.witnesses.size(); ++k) {
    if (!within_distance(poses_[j].apply(c.witnesses[k]), c.means[k], limit)) {
      return false;
    }
  }
  return true;
}

bool IntervalFit::steady(const Candidate& c) const {
  if (!std::isfinite(creep_)) {
    return true;
  }
  const std::size_t s = c.start, e = c.end;
  const double n = static_cast<double>(e - s + 1);
  const double mean_j = 0.5 * static_cast<double>(s + e);
  const double spread = n * (n * n - 1.0) / 12.0;  // sum of (j - mean_j)^2
  for (std::size_t k = 0; k < c.witnesses.size(); ++k) {
    // Least-squares slope of the witness's position against the frame index: the sum of
    // (j - mean_j) (x_j - mean) over the sum of (j - mean_j)^2. Once per final candidate.
    Eigen::Vector3d slope = Eigen::Vector3d::Zero();
    for (std::size_t j = s; j <= e; ++j) {
      slope += (static_cast<double>(j) - mean_j) * (poses_[j].apply(c.witnesses[k]) - c.means[k]);
    }
    if (!within_distance(slope / spread, Eigen::Vector3d::Zero(), creep_)) {
      return false;
    }
  }
  return true;
}

bool IntervalFit::feasible(ConstraintKind kind, std::size_t s, std::size_t e) const {
  const std::optional<Candidate> c = fit(kind, s, e);
  return c && holds(*c, tolerance(kind, s, e));
}

std::vector<double> IntervalFit::deviations(const Candidate& c, std::size_t s,
                                            std::size_t e) const {
  std::vector<double> dev(e - s + 1, 0.0);
  for (const Eigen::Vector3d& w : c.witnesses) {
    const Eigen::Vector3d mean = mean_position(w, s, e);
    for (std::size_t j = s; j <= e; ++j) {
      dev[j - s] = std::max(dev[j - s], (poses_[j].apply(w) - mean).norm());
    }
  }
  return dev;
}

Constraint IntervalFit::to_constraint(const Candidate& c) const {
  Constraint out;
  out.kind = c.kind;
  out.start = c.start;
  out.end = c.end;
  out.local_point = c.kind == ConstraintKind::rigid ? zone_.points[0] : c.local_point;
  out.point = mean_position(out.local_point, c.start, c.end);
  if (c.kind == ConstraintKind::line) {
    out.local_direction = c.local_direction;
    out.direction = ((sum_r_[c.end + 1] - sum_r_[c.start]) * c.local_direction).normalized();
  }
  out.max_drift = drift(c);
  return out;
}

}  // namespace stillpoint
