#include "detect/object_pair.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace stillpoint {
namespace {

std::size_t lookup(const Take& take, const std::string& name, const char* option) {
  const auto i = find_object(take, name);
  if (!i) {
    std::string known;
    for (std::size_t k = 0; k < take.objects.size() && k < 12; ++k) {
      known += (k ? ", " : "") + take.objects[k].name;
    }
    if (take.objects.size() > 12) {
      known += ", ...";
    }
    throw std::invalid_argument("unknown object '" + name + "' in " + option +
                                "; the take has: " + known);
  }
  return *i;
}

}  // namespace

std::vector<ObjectPair> select_pairs(const Take& take, const DetectionSettings& settings) {
  const std::size_t n = take.objects.size();
  std::vector<bool> examine(n, settings.objects.empty());
  for (const std::string& name : settings.objects) {
    examine[lookup(take, name, "--objects")] = true;
  }
  // A zone radius for no object of the take is a misspelt name, not a setting to ignore.
  for (const auto& zone : settings.zone_radii) {
    lookup(take, zone.first, "--zone");
  }
  bool world = settings.references.empty();
  bool all = false;
  std::vector<bool> reference(n, false);
  if (settings.references.empty()) {
    for (std::size_t i = 0; i < n; ++i) {
      reference[i] = take.objects[i].prop;
    }
  }
  for (const std::string& name : settings.references) {
    if (name == "world") {
      world = true;
    } else if (name == "all") {
      all = true;
      world = true;
    } else {
      reference[lookup(take, name, "--references")] = true;
    }
  }
  // Every pair in order, to `visit` until it returns false.
  const auto each_pair = [&](const auto& visit) {
    for (std::size_t o = 0; o < n; ++o) {
      if (!examine[o]) {
        continue;
      }
      if (world && !visit(ObjectPair{o, std::nullopt})) {
        return;
      }
      for (std::size_t r = 0; r < n; ++r) {
        if (r == o) {
          continue;
        }
        // Each unordered pair once: when both are examined and both are references, the later
        // object is examined against the earlier one.
        const bool r_wanted = all || reference[r];
        const bool swapped_twin = (all || reference[o]) && examine[r] && r > o;
        if (r_wanted && !swapped_twin && !visit(ObjectPair{o, r})) {
          return;
        }
      }
    }
  };
  std::size_t count = 0;
  each_pair([&](const ObjectPair&) { return ++count <= kMaxPairs; });
  if (count > kMaxPairs) {
    std::size_t props = 0;
    for (const Object& o : take.objects) {
      props += o.prop;
    }
    throw std::length_error((take.files.empty() ? std::string("the take") : take.files.front()) +
                            ": its " + std::to_string(n) + " objects (" + std::to_string(props) +
                            " of them props) make more than " + std::to_string(kMaxPairs) +
                            " object pairs, expected at most that many; choose some with "
                            "--objects or --references");
  }
  std::vector<ObjectPair> pairs;
  pairs.reserve(count);
  each_pair([&](const ObjectPair& p) {
    pairs.push_back(p);
    return true;
  });
  return pairs;
}

}  // namespace stillpoint
