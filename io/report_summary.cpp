#include "io/report_summary.hpp"
#include "kernel/ascii.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace stillpoint {
namespace {

bool is_foot_top(const std::string& name) {
  const std::string n = ascii_lower(name);
  return n.find("foot") != std::string::npos || n.find("ankle") != std::string::npos;
}

// The label after the subject ("Daphnee:LHEE": "LHEE") and the subject ("Daphnee").
std::pair<std::string, std::string> subject_and_label(const std::string& name) {
  const std::size_t colon = name.rfind(':');
  return colon == std::string::npos
             ? std::pair<std::string, std::string>{std::string(), name}
             : std::pair<std::string, std::string>{name.substr(0, colon), name.substr(colon + 1)};
}

// The length of the side prefix of `label` ("L" of "LFOOT", "Right" of "RightFoot", "R." of
// OpenSim's "R.Heel") and its side, 'L' or 'R'; 0 when it has none.
std::pair<std::size_t, char> side_prefix(const std::string& label) {
  const std::string lower = ascii_lower(label);
  if (lower.rfind("left", 0) == 0) {
    return {4, 'L'};
  }
  if (lower.rfind("right", 0) == 0) {
    return {5, 'R'};
  }
  if (label.size() >= 3 && (lower[0] == 'l' || lower[0] == 'r') &&
      (label[1] == '.' || label[1] == '_' || label[1] == '-')) {
    return {2, static_cast<char>(lower[0] == 'l' ? 'L' : 'R')};
  }
  if (label.size() >= 2 && (label[0] == 'L' || label[0] == 'R') && label[1] >= 'A' &&
      label[1] <= 'Z') {
    return {1, label[0]};
  }
  return {0, 0};
}

// Whether the label after a side prefix names a foot marker or segment: its first word
// (up to '.', '_' or '-': "Heel" of "Toe.Tip"'s side) one of the gait-lab codes, or any
// label with "toe".
bool is_foot_marker_code(const std::string& code) {
  const std::string c = ascii_lower(code);
  const std::string word = c.substr(0, c.find_first_of("._-"));
  for (const char* m : {"hee", "heel", "cal", "calc", "toe", "ank", "ankle", "fmh", "vmh", "mt1",
                        "mt2", "mt5", "mth1", "mth5", "midfoot", "fo", "to"}) {
    if (word == m) {
      return true;
    }
  }
  return c.find("toe") != std::string::npos;
}

// Whether `label` is a foot marker's: a side prefix, then a foot marker code.
bool is_side_foot_label(const std::string& label, char* side = nullptr) {
  const auto [n, m] = side_prefix(label);
  if (side != nullptr) {
    *side = m;
  }
  return n > 0 && is_foot_marker_code(label.substr(n));
}

}  // namespace

char name_side(const std::string& name) {
  const std::string label = subject_and_label(name).second;
  if (const char side = side_prefix(label).second) {
    return side;
  }
  // A side after a separator at the end: "Foot_L", "foot.l", "calcn_r".
  const std::size_t n = label.size();
  if (n >= 3 && (label[n - 2] == '_' || label[n - 2] == '.' || label[n - 2] == '-')) {
    const char c = label[n - 1];
    return c == 'L' || c == 'l' ? 'L' : c == 'R' || c == 'r' ? 'R' : 0;
  }
  return 0;
}

namespace {

std::vector<char> objects_with_children(const Take& take) {
  std::vector<char> has_children(take.objects.size(), 0);
  for (const Object& o : take.objects) {
    if (o.parent) {
      has_children[*o.parent] = 1;
    }
  }
  return has_children;
}

// Whether object i is a marker or segment of no hierarchy (as a C3D or TRC file's are), no
// prop.
bool is_loose(const Take& take, std::size_t i, const std::vector<char>& has_children) {
  const Object& o = take.objects[i];
  return !o.parent && !has_children[i] && !o.prop;
}

// Whether object i is a foot marker or segment of `side` of `subject` (foot_parts): loose,
// its label a side prefix and a foot marker code ("LHEE", "R.Ankle.Lat").
bool is_side_foot_marker(const Take& take, std::size_t i, const std::vector<char>& has_children,
                         const std::string& subject, char side) {
  if (!is_loose(take, i, has_children)) {
    return false;
  }
  const auto [s, l] = subject_and_label(take.objects[i].name);
  char m = 0;
  return s == subject && is_side_foot_label(l, &m) && m == side;
}

// Whether object i is a foot of its own (feet_of): named with foot or ankle, under no parent
// so named, and not a loose foot marker.
bool is_foot_of_its_own(const Take& take, std::size_t i, const std::vector<char>& has_children) {
  const Object& o = take.objects[i];
  if (!is_foot_top(o.name) || (o.parent && is_foot_top(take.objects[*o.parent].name))) {
    return false;
  }
  return !(is_loose(take, i, has_children) && is_side_foot_label(subject_and_label(o.name).second));
}

// foot_parts, with objects_with_children(take).
std::vector<std::size_t> foot_parts(const Take& take, std::size_t foot,
                                    const std::vector<char>& has_children) {
  const std::string subject = subject_and_label(take.objects[foot].name).first;
  const char side = name_side(take.objects[foot].name);
  std::vector<std::size_t> parts;
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (is_under(take, i, foot) ||
        (side != 0 && is_side_foot_marker(take, i, has_children, subject, side))) {
      parts.push_back(i);
    }
  }
  return parts;
}

}  // namespace

std::vector<std::size_t> foot_parts(const Take& take, std::size_t foot) {
  return foot_parts(take, foot, objects_with_children(take));
}

std::vector<FootSummary> feet_of(const Take& take) {
  const std::vector<char> has_children = objects_with_children(take);
  std::vector<FootSummary> feet;
  std::set<std::pair<std::string, char>> sided;  // the subjects' sides with a foot segment
  for (std::size_t f = 0; f < take.objects.size(); ++f) {
    const Object& o = take.objects[f];
    if (!is_foot_of_its_own(take, f, has_children)) {
      continue;
    }
    FootSummary foot;
    foot.foot = o.name;
    foot.object = f;
    foot.parts = foot_parts(take, f, has_children);
    feet.push_back(std::move(foot));
    sided.insert({subject_and_label(o.name).first, name_side(o.name)});
  }
  // Foot markers of a side that no foot segment names: a foot of their own.
  std::map<std::pair<std::string, char>, std::vector<std::size_t>> markers;
  std::vector<std::pair<std::string, char>> order;
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    const auto [subject, label] = subject_and_label(take.objects[i].name);
    const std::pair<std::string, char> key{subject, side_prefix(label).second};
    if (key.second == 0 || sided.count(key) != 0 ||
        !is_side_foot_marker(take, i, has_children, key.first, key.second)) {
      continue;
    }
    std::vector<std::size_t>& parts = markers[key];
    if (parts.empty()) {
      order.push_back(key);
    }
    parts.push_back(i);
  }
  for (const auto& key : order) {
    FootSummary foot;
    foot.foot = (key.first.empty() ? std::string() : key.first + ":") +
                (key.second == 'L' ? "left foot" : "right foot");
    foot.parts = markers[key];
    foot.object = foot.parts.front();
    feet.push_back(std::move(foot));
  }
  return feet;
}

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

std::vector<std::string> describe_gaps(const Take& take, const GapSummary& gaps,
                                       bool split_at_gaps) {
  if (gaps.objects == 0) {
    return {};
  }
  return {std::to_string(gaps.objects) + " of " + std::to_string(take.objects.size()) +
              " objects filled in on some frames (up to " + std::to_string(gaps.most_frames) +
              " each)",
          split_at_gaps ? std::string("constraints end there (split at gaps)")
                        : std::to_string(gaps.constraints) + " constraint" +
                              (gaps.constraints == 1 ? " spans" : "s span") +
                              " such frames; --split-at-gaps ends constraints there"};
}

ReportSummary summarize(const Take& take, const std::vector<Constraint>& constraints,
                        const std::vector<char>& prop_examined_with_holder) {
  ReportSummary s;
  for (const Object& o : take.objects) {
    const std::size_t filled = o.filled_frames();
    s.gaps.objects += filled > 0;
    s.gaps.most_frames = std::max(s.gaps.most_frames, filled);
  }
  for (const Constraint& c : constraints) {
    s.gaps.constraints += s.gaps.objects > 0 && interpolated_frames(take, c) > 0;
  }
  for (const Constraint& c : constraints) {
    (c.kind == ConstraintKind::rigid  ? s.rigid
     : c.kind == ConstraintKind::line ? s.line
                                      : s.point)++;
  }
  for (FootSummary& foot : feet_of(take)) {
    std::vector<char> part(take.objects.size(), 0);
    for (const std::size_t i : foot.parts) {
      part[i] = 1;
    }
    std::vector<bool> covered(take.frames, false);
    for (const Constraint& c : constraints) {
      if (!c.reference && part[c.object]) {
        for (std::size_t i = c.start; i <= c.end; ++i) {
          covered[i] = true;
        }
      }
    }
    for (std::size_t i = 0; i < take.frames; ++i) {
      if (covered[i] && (i == 0 || !covered[i - 1])) {
        foot.prints.emplace_back(i, i);
      }
      if (covered[i]) {
        foot.prints.back().second = i;
      }
    }
    s.feet.push_back(std::move(foot));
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
