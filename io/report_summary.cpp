#include "io/report_summary.hpp"
#include "kernel/ascii.hpp"

#include <algorithm>
#include <optional>

namespace stillpoint {
namespace {

bool is_foot_top(const std::string& name) {
  const std::string n = ascii_lower(name);
  return n.find("foot") != std::string::npos || n.find("ankle") != std::string::npos;
}

}  // namespace

bool is_foot_name(const std::string& name) {
  const std::string n = ascii_lower(name);
  return is_foot_top(name) || n.find("toe") != std::string::npos;
}

bool is_under(const Take& take, std::size_t i, std::size_t ancestor) {
  for (std::optional<std::size_t> k = i; k; k = take.objects[*k].parent) {
    if (*k == ancestor) {
      return true;
    }
  }
  return false;
}

Eigen::Vector3d up_axis(const Take& take) {
  if (!take.up.isZero()) {
    return take.up;
  }
  // Feet are below the body's centroid (not below its root: some rigs keep the root on the
  // ground).
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t f = 0; f < take.frames; f += std::max<std::size_t>(1, take.frames / 64)) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d feet = Eigen::Vector3d::Zero();
    std::size_t n_feet = 0;
    for (const Object& o : take.objects) {
      centroid += o.world[f].translation;
      if (is_foot_name(o.name)) {
        feet += o.world[f].translation;
        ++n_feet;
      }
    }
    if (n_feet > 0) {
      sum +=
          centroid / static_cast<double>(take.objects.size()) - feet / static_cast<double>(n_feet);
    }
  }
  int axis = 1;
  if (sum.squaredNorm() > 0) {
    sum.cwiseAbs().maxCoeff(&axis);
  }
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  up[axis] = sum[axis] < 0 ? -1.0 : 1.0;
  return up;
}

ReportSummary summarize(const Take& take, const std::vector<Constraint>& constraints,
                        const std::vector<char>& prop_examined_with_holder) {
  ReportSummary s;
  for (const Constraint& c : constraints) {
    (c.kind == ConstraintKind::rigid  ? s.rigid
     : c.kind == ConstraintKind::line ? s.line
                                      : s.point)++;
  }
  for (std::size_t f = 0; f < take.objects.size(); ++f) {
    const Object& o = take.objects[f];
    if (!is_foot_top(o.name) || (o.parent && is_foot_top(take.objects[*o.parent].name))) {
      continue;
    }
    std::vector<bool> covered(take.frames, false);
    for (const Constraint& c : constraints) {
      if (!c.reference && is_under(take, c.object, f)) {
        for (std::size_t i = c.start; i <= c.end; ++i) {
          covered[i] = true;
        }
      }
    }
    FootSummary foot{o.name, f, 0, 0};
    for (std::size_t i = 0; i < take.frames; ++i) {
      foot.frames += covered[i];
      foot.footprints += covered[i] && (i == 0 || !covered[i - 1]);
    }
    s.feet.push_back(foot);
  }
  for (std::size_t p = 0; p < take.objects.size(); ++p) {
    if (!take.objects[p].prop) {
      continue;
    }
    std::vector<char> still(take.frames, 0), held(take.frames, 0);
    for (const Constraint& c : constraints) {
      const bool world = c.object == p && !c.reference;
      const std::optional<std::size_t> other =
          c.object == p ? c.reference : (c.reference == p ? std::optional(c.object) : std::nullopt);
      if (world || (other && !take.objects[*other].prop)) {
        std::vector<char>& covered = world ? still : held;
        std::fill(covered.begin() + static_cast<std::ptrdiff_t>(c.start),
                  covered.begin() + static_cast<std::ptrdiff_t>(c.end) + 1, 1);
      }
    }
    PropSummary prop{take.objects[p].name, p, 0, 0, true};
    prop.held_examined = prop_examined_with_holder.empty() || prop_examined_with_holder.at(p) != 0;
    for (std::size_t i = 0; i < take.frames; ++i) {
      prop.moving_frames += !still[i];
      prop.held_frames += !still[i] && held[i];
    }
    s.props.push_back(prop);
  }
  return s;
}

}  // namespace stillpoint
