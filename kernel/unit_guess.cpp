#include "kernel/unit_guess.hpp"
#include "kernel/ascii.hpp"
#include "kernel/order_statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace stillpoint {
namespace {

constexpr double kBodySize = 1.45;  // m, largest side of a standing adult's joint bounding box
constexpr double kHandSize = 0.18;  // m, wrist to fingertips

bool name_has_any(const std::string& name, std::initializer_list<const char*> words) {
  const std::string l = ascii_lower(name);
  return std::any_of(words.begin(), words.end(),
                     [&](const char* w) { return l.find(w) != std::string::npos; });
}

std::size_t root_of(const Take& take, std::size_t i) {
  while (take.objects[i].parent) {
    i = *take.objects[i].parent;
  }
  return i;
}

}  // namespace

double UnitGuess::misfit(Unit u) const {
  const double ratio = size * metres_per_unit(u) / expected;
  return std::max(ratio, 1.0 / ratio);
}

UnitGuess guess_unit(const Take& take, const std::vector<std::size_t>& files) {
  const auto counted = [&](std::size_t i) {
    return files.empty() ||
           std::find(files.begin(), files.end(), take.objects[i].file) != files.end();
  };
  // Pick the root hierarchy with the most joints.
  std::vector<std::size_t> count(take.objects.size(), 0);
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (counted(i)) {
      ++count[root_of(take, i)];
    }
  }
  std::size_t best = take.objects.size();
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (count[i] > 1 && (best == take.objects.size() || count[i] > count[best])) {
      best = i;
    }
  }
  if (best == take.objects.size() || take.frames == 0) {
    return {Unit::m, "no skeleton to measure (props only); assuming metres"};
  }
  std::vector<std::size_t> members;
  bool body = false;
  bool hand = false;
  for (std::size_t i = 0; i < take.objects.size(); ++i) {
    if (!counted(i) || root_of(take, i) != best || take.objects[i].prop) {
      continue;  // a prop inside the hierarchy (mark_detached_props) is not the body
    }
    members.push_back(i);
    const std::string& n = take.objects[i].name;
    body = body || name_has_any(n, {"foot", "ankle", "toe", "knee", "leg", "thigh"});
    hand = hand || name_has_any(n, {"wrist", "finger", "thumb", "index", "pinky", "hand"});
  }
  const bool hand_only = hand && !body;

  const std::size_t samples = std::min<std::size_t>(64, take.frames);
  std::vector<double> sizes;
  for (std::size_t s = 0; s < samples; ++s) {
    const std::size_t f = samples == 1 ? 0 : s * (take.frames - 1) / (samples - 1);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
    Eigen::Vector3d hi = -lo;
    for (std::size_t i : members) {
      if (take.objects[i].parent) {
        const Eigen::Vector3d& q = take.objects[i].world[f].translation;
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
    }
    sizes.push_back((hi - lo).maxCoeff());
  }
  const double size = nth_smallest(sizes, sizes.size() / 2);
  if (!(size > 0.0) || !std::isfinite(size)) {
    return {Unit::m, "the skeleton has no extent; assuming metres"};
  }
  UnitGuess out;
  out.measured = true;
  out.size = size;
  out.expected = hand_only ? kHandSize : kBodySize;
  constexpr std::array<Unit, 6> kUnits{Unit::m, Unit::dm, Unit::cm, Unit::mm, Unit::in, Unit::cmu};
  double best_err = INFINITY;
  for (Unit u : kUnits) {
    // |log| of the ratio, ranked without the log.
    const double err = out.misfit(u);
    if (err < best_err) {
      best_err = err;
      out.unit = u;
    }
  }
  const Unit unit = out.unit;
  const double expected = out.expected;
  std::ostringstream why;
  why.precision(4);
  why << "skeleton '" << take.objects[best].name << "' measures " << size
      << " file units (median largest side of its joint bounding box); as "
      << (hand_only ? "a hand" : "a body") << " of about " << expected << " m that is "
      << unit_name(unit) << " (" << size * metres_per_unit(unit) << " m); set --unit to override";
  out.reason = why.str();
  return out;
}

}  // namespace stillpoint
