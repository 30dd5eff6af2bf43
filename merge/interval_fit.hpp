#pragma once
// Least-squares fits of still geometry over a frame interval (paper §3.2: the geometry of a
// merged constraint is evaluated over its whole duration).
//
// For relative poses M_j = (R_j, t_j), j in [s, e], a local point p is still when M_j p is
// the same for every j. The fit minimises sum_j |M_j p - P|^2 over p and P, which is
// p^T A p + 2 g^T p + c with A = sum_j (R_j - Rm)^T (R_j - Rm), Rm the mean rotation matrix.
// A's eigenvectors with eigenvalue <= n * 1e-8 are directions the motion leaves free (no
// rotation about them); along those the point is pulled to the zone centre.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <boost/container/small_vector.hpp>

#include "detect/zone.hpp"
#include "kernel/constraint.hpp"
#include "kernel/rigid_transform.hpp"
#include "merge/interval_cache.hpp"

namespace stillpoint {

// A fitted candidate: its geometry in object coordinates, and the object points whose
// stillness it asserts (rigid: the zone's points; line: two points a zone extent either side
// of its point; point: the point).
struct Candidate {
  ConstraintKind kind = ConstraintKind::rigid;
  std::size_t start = 0;
  std::size_t end = 0;
  Eigen::Vector3d local_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d local_direction = Eigen::Vector3d::Zero();
  // Inline for up to four points (lines and points, and the zones of most segments): the
  // sweeps make thousands of candidates per pair.
  boost::container::small_vector<Eigen::Vector3d, 4> witnesses;
  boost::container::small_vector<Eigen::Vector3d, 4> means;  // over [start, end], reference coords
};

class IntervalFit {
 public:
  static constexpr double kDimensionRatio = 2.0;

  // `poses` and `zone` must outlive the fitter. drift_tolerance and floor (deviations that
  // are rounding, not motion) in file units.
  // creep: the largest steady speed of a witness (least-squares slope of its position over
  // the interval), file units per frame; a geometry sliding faster is not still, however
  // short its window (a slow slide fits within any drift tolerance for a while).
  IntervalFit(const std::vector<RigidTransform>& poses, const Zone& zone, double drift_tolerance,
              double floor, double creep = INFINITY);

  // The best geometry of `kind` over frames [s, e], s < e; nullopt when the motion does not
  // determine it (a line needs rotation) or, when in_zone, it misses the zone.
  std::optional<Candidate> fit(ConstraintKind kind, std::size_t s, std::size_t e,
                               bool in_zone = true) const;

  // The largest distance of a witness from its mean position over [c.start, c.end]; once
  // that reaches `cap`, some distance of at least `cap`.
  double drift(const Candidate& c, double cap = INFINITY) const;

  // The tolerance a candidate of `kind` over [s, e] must meet: the drift tolerance, and for
  // rigid and line candidates also kDimensionRatio times the drift of the best point over the
  // same frames (at least `floor`). A body that turns about a pivot is not rigid, and a line
  // whose direction wanders about a fixed point is not a hinge, even when the drift tolerance
  // would allow it: dimension decides between candidates (DESIGN.md §3).
  double tolerance(ConstraintKind kind, std::size_t s, std::size_t e) const;

  // Whether every witness of c stays within `limit` of its mean on every frame of c's interval.
  bool holds(const Candidate& c, double limit) const;

  // Whether no witness of c slides steadily faster than the creep limit over its interval.
  bool steady(const Candidate& c) const;

  // fit() succeeds and holds() within tolerance(). (steady() is checked on the final,
  // refined constraint only: over a few frames the slope is mostly noise.)
  bool feasible(ConstraintKind kind, std::size_t s, std::size_t e) const;

  // The drift tolerance, file units.
  double drift_tolerance() const { return drift_; }

  // Whether frame j's witnesses of c lie within `limit` of their means over c's interval.
  bool frame_holds(const Candidate& c, std::size_t j, double limit) const;

  // Per frame of [s, e], the largest distance of a witness from its mean over [s, e].
  std::vector<double> deviations(const Candidate& c, std::size_t s, std::size_t e) const;

  // The reported constraint for candidate c of `pair`.
  Constraint to_constraint(const Candidate& c) const;

 private:
  // The least-squares geometry over one interval, before any zone test: the best point,
  // and the best line when the motion determines one. Line and point fits and the
  // tolerance share it (one eigen-decomposition per interval).
  struct Geometry {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    std::optional<Eigen::Vector3d> line_point;
    Eigen::Vector3d line_direction = Eigen::Vector3d::Zero();
    double tolerance = -1.0;  // tolerance() of rigid and line candidates; < 0 until asked
  };

  Geometry& geometry(std::size_t s, std::size_t e) const;
  void with_means(Candidate& c) const;
  Eigen::Vector3d mean_position(const Eigen::Vector3d& local, std::size_t s, std::size_t e) const;

  const std::vector<RigidTransform>& poses_;
  const Zone& zone_;
  double drift_;
  double floor_;
  double creep_;
  // Prefix sums over frames, so that a fit over any interval costs O(1): sum of R_j, of
  // t_j - origin_, and of R_j^T (t_j - origin_) over frames 0..k-1 at index k.
  Eigen::Vector3d origin_;
  std::vector<Eigen::Matrix3d> sum_r_;
  std::vector<Eigen::Vector3d> sum_t_;
  std::vector<Eigen::Vector3d> sum_rt_;
  // Geometry by interval: the sweeps, the tolerances and the refinement ask for the same
  // intervals again.
  mutable IntervalCache<Geometry> geometry_cache_;
};

}  // namespace stillpoint
