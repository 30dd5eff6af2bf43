#include "io/c3d_objects.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "kernel/order_statistics.hpp"
#include "kernel/slerp.hpp"

namespace stillpoint {
namespace {

bool seen(const double* p) {
  return !std::isnan(p[0]);
}

// One marker's positions on every frame, gaps filled (c3d_objects.hpp); empty when it is never
// seen. `filled`, when given, gets 1 on the frames filled in.
std::vector<Eigen::Vector3d> filled_track(const C3dFile& file, std::size_t point,
                                          std::vector<char>* filled = nullptr) {
  std::vector<std::size_t> frames;
  for (std::size_t f = 0; f < file.frames; ++f) {
    if (seen(file.at(f, point))) {
      frames.push_back(f);
    }
  }
  std::vector<Eigen::Vector3d> out;
  if (frames.empty()) {
    return out;
  }
  if (filled != nullptr && frames.size() < file.frames) {
    filled->assign(file.frames, 1);
    for (const std::size_t f : frames) {
      (*filled)[f] = 0;
    }
  }
  const auto pos = [&](std::size_t f) { return Eigen::Vector3d(file.at(f, point)); };
  out.resize(file.frames);
  std::size_t k = 0;  // frames[k] is the next seen frame at or after f
  for (std::size_t f = 0; f < file.frames; ++f) {
    while (k < frames.size() && frames[k] < f) {
      ++k;
    }
    if (k < frames.size() && frames[k] == f) {
      out[f] = pos(f);
    } else if (k == 0) {
      out[f] = pos(frames.front());
    } else if (k == frames.size()) {
      out[f] = pos(frames.back());
    } else {
      const std::size_t a = frames[k - 1], b = frames[k];
      const double w = static_cast<double>(f - a) / static_cast<double>(b - a);
      out[f] = (1.0 - w) * pos(a) + w * pos(b);
    }
  }
  return out;
}

// The 99th percentile of |d - median d| over the frames where both markers are seen; nullopt
// when they are never seen together.
std::optional<double> distance_spread(const C3dFile& file, std::size_t i, std::size_t j) {
  std::vector<double> d;
  for (std::size_t f = 0; f < file.frames; ++f) {
    const double* a = file.at(f, i);
    const double* b = file.at(f, j);
    if (seen(a) && seen(b)) {
      d.push_back((Eigen::Vector3d(a) - Eigen::Vector3d(b)).norm());
    }
  }
  if (d.empty()) {
    return std::nullopt;
  }
  const double middle = median(d);
  for (double& x : d) {
    x = std::abs(x - middle);
  }
  return nth_smallest(d, (d.size() - 1) * 99 / 100);
}

// The members of a marker group to leave out so that the others keep their distances within
// `limit` (distance_spread): none when all do; the fewest found by dropping, one at a time,
// the marker with the most loose distances (on ties, the largest sum of spreads), at most a
// quarter of the group (a box with a marker that came loose, or one mislabelled for a few
// frames, stays a rigid body). Every member when no three-quarters of the group, and at least
// three, hold together: markers on skin.
std::vector<std::size_t> loose_markers(const C3dFile& file, const std::vector<std::size_t>& members,
                                       double limit) {
  const std::size_t m = members.size();
  const std::size_t droppable = m / 4;
  if (m < 3) {
    return members;
  }
  std::vector<double> spreads(m * m, -1.0);  // < 0: not measured yet
  const auto spread = [&](std::size_t a, std::size_t b) {
    double& v = spreads[a * m + b];
    if (v < 0.0) {
      const std::optional<double> s = distance_spread(file, members[a], members[b]);
      v = spreads[b * m + a] = s ? *s : INFINITY;
    }
    return v;
  };
  // A marker kept has loose distances to dropped markers only, at most `droppable` of them:
  // more than `droppable` markers with more is markers on skin (decided after a few rows).
  std::size_t must_drop = 0;
  for (std::size_t a = 0; a < m && must_drop <= droppable; ++a) {
    std::size_t loose = 0;
    for (std::size_t b = 0; b < m && loose <= droppable; ++b) {
      loose += b != a && !(spread(a, b) <= limit);
    }
    must_drop += loose > droppable;
  }
  if (must_drop > droppable) {
    return members;
  }
  std::vector<std::size_t> degree(m, 0);
  std::vector<double> total(m, 0.0);  // the sum of a marker's spreads, for ties
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) {
      const double v = spread(a, b);
      total[a] += v;
      total[b] += v;
      if (!(v <= limit)) {
        ++degree[a];
        ++degree[b];
        ++pairs;
      }
    }
  }
  std::vector<std::size_t> out;
  std::vector<char> dropped(m, 0);
  while (pairs > 0) {
    if (out.size() == droppable) {
      return members;
    }
    std::size_t worst = 0;
    for (std::size_t a = 1; a < m; ++a) {
      if (!dropped[a] && (dropped[worst] || std::make_pair(degree[a], total[a]) >
                                                std::make_pair(degree[worst], total[worst]))) {
        worst = a;
      }
    }
    dropped[worst] = 1;
    out.push_back(members[worst]);
    for (std::size_t b = 0; b < m; ++b) {
      if (!dropped[b] && !(spread(worst, b) <= limit)) {
        --degree[b];
        --pairs;
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    c += p;
  }
  return c / static_cast<double>(points.size());
}

// The rigid motion (R, t) minimising sum |R l_k + t - x_k|^2 (Kabsch), over at least three
// pairs whose local points are not on one line.
RigidTransform kabsch(const std::vector<Eigen::Vector3d>& local,
                      const std::vector<Eigen::Vector3d>& world) {
  const Eigen::Vector3d cl = centroid(local), cw = centroid(world);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < local.size(); ++k) {
    h += (local[k] - cl) * (world[k] - cw).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  RigidTransform m;
  m.rotation = svd.matrixV() * d * svd.matrixU().transpose();
  m.translation = cw - m.rotation * cl;
  return m;
}

// Whether points span a plane: the second singular value of their spread about the centroid
// is more than a thousandth of the first.
bool spans_a_plane(const std::vector<Eigen::Vector3d>& points) {
  const Eigen::Vector3d c = centroid(points);
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    s += (p - c) * (p - c).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(s);
  const Eigen::Vector3d sv = svd.singularValues();
  return sv[0] > 0.0 && sv[1] > 1e-6 * sv[0];  // variances: a thousandth of the extent, squared
}

// The object of a rigid cluster of markers `members`, or nullopt when no frame sees them all.
std::optional<Object> cluster_object(const C3dFile& file, const std::vector<std::size_t>& members) {
  std::optional<std::size_t> reference;
  for (std::size_t f = 0; f < file.frames && !reference; ++f) {
    if (std::all_of(members.begin(), members.end(),
                    [&](std::size_t m) { return seen(file.at(f, m)); })) {
      reference = f;
    }
  }
  if (!reference) {
    return std::nullopt;
  }
  std::vector<Eigen::Vector3d> local;
  for (const std::size_t m : members) {
    local.emplace_back(file.at(*reference, m));
  }
  const Eigen::Vector3d origin = centroid(local);
  for (Eigen::Vector3d& l : local) {
    l -= origin;
  }
  if (!spans_a_plane(local)) {
    return std::nullopt;
  }
  Object o;
  o.world.resize(file.frames);
  std::vector<char> posed(file.frames, 0);
  std::vector<Eigen::Vector3d> l, w;
  for (std::size_t f = 0; f < file.frames; ++f) {
    l.clear();
    w.clear();
    for (std::size_t k = 0; k < members.size(); ++k) {
      const double* x = file.at(f, members[k]);
      if (seen(x)) {
        l.push_back(local[k]);
        w.emplace_back(x);
      }
    }
    if (l.size() >= 3 && spans_a_plane(l)) {
      o.world[f] = kabsch(l, w);
      posed[f] = 1;
    }
  }
  if (std::find(posed.begin(), posed.end(), 0) != posed.end()) {
    o.filled.resize(file.frames);
    for (std::size_t f = 0; f < file.frames; ++f) {
      o.filled[f] = posed[f] ? 0 : 1;
    }
  }
  // Unposed frames: interpolated between the posed frames around them, held at the ends.
  std::optional<std::size_t> before;
  for (std::size_t f = 0; f < file.frames; ++f) {
    if (posed[f]) {
      before = f;
      continue;
    }
    std::size_t after = f;
    while (after < file.frames && !posed[after]) {
      ++after;
    }
    for (std::size_t g = f; g < after; ++g) {
      if (!before) {
        o.world[g] = o.world[after];
      } else if (after == file.frames) {
        o.world[g] = o.world[*before];
      } else {
        const double t = static_cast<double>(g - *before) / static_cast<double>(after - *before);
        const Eigen::Quaterniond qa(o.world[*before].rotation), qb(o.world[after].rotation);
        o.world[g].rotation = slerp(qa, qb, t).toRotationMatrix();
        o.world[g].translation =
            (1.0 - t) * o.world[*before].translation + t * o.world[after].translation;
      }
    }
    f = after - 1;
  }
  o.zone = {Eigen::Vector3d::Zero()};
  o.zone.insert(o.zone.end(), local.begin(), local.end());
  o.prop = true;
  return o;
}

// Whether points o, a, l, p are the origin and axis ends of a coordinate system on every frame
// where all four are seen (at least one): three mutually orthogonal axes (cosines within
// 0.01) of one length (within 1 %). Models scale the axes by a segment length that may vary.
bool coordinate_system(const C3dFile& file, std::size_t o, std::size_t a, std::size_t l,
                       std::size_t p) {
  bool any = false;
  for (std::size_t f = 0; f < file.frames; ++f) {
    const double *po = file.at(f, o), *pa = file.at(f, a), *pl = file.at(f, l), *pp = file.at(f, p);
    if (!seen(po) || !seen(pa) || !seen(pl) || !seen(pp)) {
      continue;
    }
    const Eigen::Vector3d origin(po);
    const Eigen::Vector3d u[3] = {Eigen::Vector3d(pa) - origin, Eigen::Vector3d(pl) - origin,
                                  Eigen::Vector3d(pp) - origin};
    const double len = u[2].norm();
    for (int i = 0; i < 3; ++i) {
      if (!(len > 0.0) || !(std::abs(u[i].norm() - len) <= 0.01 * len) ||
          !(std::abs(u[i].dot(u[(i + 1) % 3])) <= 0.01 * len * len)) {
        return false;
      }
    }
    any = true;
  }
  return any;
}

// The group a marker's label names: the subject before a colon ("box:corner", as Vicon
// writes them); without one, the label without its trailing number or its last part after
// '_' or '-' ("Box_3", "box3", "box-front"); empty for a label with none of these ("LHEE").
std::string marker_group(const std::string& label) {
  const std::size_t colon = label.find(':');
  if (colon != std::string::npos) {
    return label.substr(0, colon);
  }
  const auto is_separator = [](char c) { return c == '_' || c == '-' || c == ' ' || c == '.'; };
  std::string stem = label;
  while (!stem.empty() && stem.back() >= '0' && stem.back() <= '9') {
    stem.pop_back();
  }
  if (stem.size() == label.size()) {
    const std::size_t cut = label.find_last_of("_- .");
    stem = cut == std::string::npos ? std::string() : label.substr(0, cut);
  }
  while (!stem.empty() && is_separator(stem.back())) {
    stem.pop_back();
  }
  return stem;
}

// The segment of a modelled coordinate system: points `o`, `a`, `l`, `p` (origin, anterior,
// lateral and proximal axis ends, as Vicon's Plug-in Gait and pyCGM2 write them). Its
// rotation has columns a - o, the part of l - o orthogonal to it, and their cross product;
// its zone runs from the origin to the proximal point (the segment's length).
Object axes_object(const C3dFile& file, std::size_t o, std::size_t a, std::size_t l,
                   std::size_t p) {
  const std::vector<Eigen::Vector3d> to = filled_track(file, o), ta = filled_track(file, a),
                                     tl = filled_track(file, l), tp = filled_track(file, p);
  Object obj;
  obj.world.resize(file.frames);
  for (std::size_t f = 0; f < file.frames; ++f) {
    if (!(seen(file.at(f, o)) && seen(file.at(f, a)) && seen(file.at(f, l)) &&
          seen(file.at(f, p)))) {
      obj.filled.resize(file.frames, 0);
      obj.filled[f] = 1;
    }
  }
  std::vector<double> lengths;
  for (std::size_t f = 0; f < file.frames; ++f) {
    const Eigen::Vector3d e1 = (ta[f] - to[f]).normalized();
    const Eigen::Vector3d lateral = tl[f] - to[f];
    const Eigen::Vector3d e2 = (lateral - e1 * e1.dot(lateral)).normalized();
    RigidTransform& m = obj.world[f];
    m.rotation.col(0) = e1;
    m.rotation.col(1) = e2;
    m.rotation.col(2) = e1.cross(e2);
    m.translation = to[f];
    lengths.push_back((m.rotation.transpose() * (tp[f] - to[f])).z());
  }
  // The proximal end on the third axis, at the median length.
  obj.zone = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, median(std::move(lengths)))};
  return obj;
}

}  // namespace

std::vector<Object> c3d_objects(const C3dFile& file, std::size_t file_index,
                                double metres_per_unit) {
  const double spread_limit = kRigidClusterSpread / metres_per_unit;
  const auto is_derived = [&](const std::string& label) {
    return std::find(file.derived.begin(), file.derived.end(), label) != file.derived.end();
  };
  std::map<std::string, std::size_t> by_label;
  for (std::size_t p = file.points(); p-- > 0;) {
    by_label[file.labels[p]] = p;  // the first of repeated labels
  }
  // What the points become, in the file order of their first point: a modelled segment, or a
  // group of markers (named, or a lone marker).
  struct Part {
    std::string name;
    std::vector<std::size_t> members;  // points, in file order
    bool named_group = false;          // a group by label (marker_group), not a lone marker
    std::optional<Object> segment;
  };
  std::vector<Part> parts;
  // Modelled segments: labels STEM + O, A, L, P forming a coordinate system.
  std::vector<char> used(file.points(), 0);
  for (std::size_t p = 0; p < file.points(); ++p) {
    const std::string& label = file.labels[p];
    if (label.size() < 2 || label.back() != 'O' || is_derived(label)) {
      continue;
    }
    const std::string stem = label.substr(0, label.size() - 1);
    std::size_t axis[3];
    bool found = true;
    for (int k = 0; k < 3; ++k) {
      const auto it = by_label.find(stem + "ALP"[k]);
      found = found && it != by_label.end() && !is_derived(it->first) && !used[it->second];
      axis[k] = found ? it->second : 0;
    }
    if (!found || !coordinate_system(file, p, axis[0], axis[1], axis[2])) {
      continue;
    }
    used[p] = used[axis[0]] = used[axis[1]] = used[axis[2]] = 1;
    parts.push_back({stem, {p}, false, axes_object(file, p, axis[0], axis[1], axis[2])});
  }
  // Markers by group; a marker without one is a part of its own (with any others of its label).
  std::map<std::string, std::size_t> group_part, lone_part;
  for (std::size_t p = 0; p < file.points(); ++p) {
    const std::string& label = file.labels[p];
    if (used[p] || is_derived(label)) {
      continue;
    }
    const std::string group = marker_group(label);
    const bool named = !group.empty();
    const auto [it, fresh] =
        (named ? group_part : lone_part).emplace(named ? group : label, parts.size());
    if (fresh) {
      parts.push_back({named ? group : label, {}, named, std::nullopt});
    }
    parts[it->second].members.push_back(p);
  }
  // Parts in the file order of their first point.
  std::vector<std::size_t> order(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    order[k] = k;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return parts[a].members.front() < parts[b].members.front();
  });
  // A subject of one or two markers that keep their distance (c3d_objects.hpp): a prop when
  // at least three markers of other parts are no cluster's.
  const auto small_subject = [&](const Part& part) {
    const std::vector<std::size_t>& m = part.members;
    if (!part.named_group || m.size() > 2 ||
        file.labels[m.front()].find(':') == std::string::npos) {
      return false;
    }
    if (m.size() == 1) {
      return true;
    }
    const std::optional<double> spread = distance_spread(file, m[0], m[1]);
    return spread && *spread <= spread_limit;
  };
  std::vector<std::size_t> small;  // objects of small subjects, indices into `out`
  std::size_t body_markers = 0;    // other markers that are no cluster's
  std::vector<Object> out;
  const auto add = [&](Object o, const std::string& name) {
    o.name = name;
    o.file = file_index;
    out.push_back(std::move(o));
  };
  for (const std::size_t k : order) {
    Part& part = parts[k];
    if (part.segment) {
      add(std::move(*part.segment), part.name);
      continue;
    }
    std::vector<std::size_t> members = part.members;
    std::vector<std::size_t> loose;  // members left out of the group's rigid body
    if (part.named_group) {
      loose = loose_markers(file, members, spread_limit);
    }
    const auto is_loose = [&](std::size_t m) {
      return std::find(loose.begin(), loose.end(), m) != loose.end();
    };
    std::vector<std::size_t> rigid;
    std::copy_if(members.begin(), members.end(), std::back_inserter(rigid),
                 [&](std::size_t m) { return !is_loose(m); });
    if (part.named_group && rigid.size() >= 3) {
      if (std::optional<Object> o = cluster_object(file, rigid)) {
        add(std::move(*o), part.name);
        members = loose;
      }
    }
    const bool candidate = small_subject(part);
    for (const std::size_t m : members) {
      Object o;
      const std::vector<Eigen::Vector3d> track = filled_track(file, m, &o.filled);
      if (track.empty()) {
        continue;
      }
      if (candidate) {
        small.push_back(out.size());
      } else {
        ++body_markers;
      }
      o.world.resize(file.frames);
      for (std::size_t f = 0; f < file.frames; ++f) {
        o.world[f].translation = track[f];
      }
      add(std::move(o), file.labels[m]);
    }
  }
  if (body_markers >= 3) {
    for (const std::size_t k : small) {
      out[k].prop = true;
    }
  }
  // Markers and their clusters are no hierarchy: the clusters (and small subjects) are the
  // props.
  for (Object& o : out) {
    o.prop_from_file = true;
  }
  return out;
}

}  // namespace stillpoint
