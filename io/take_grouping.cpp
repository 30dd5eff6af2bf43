#include "io/take_grouping.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <numeric>

#include "io/bvh_file.hpp"
#include "io/take_loader.hpp"
#include "kernel/ascii.hpp"
#include "kernel/parallel_for.hpp"
#include "kernel/take.hpp"

namespace stillpoint {
namespace {

struct FileHeader {
  bool bvh = false;  // a BVH file whose header was read
  bool prop = false;
  std::size_t frames = 0;
  double frame_time = 0.0;
  std::string folder;
  std::string stem;
};

FileHeader header_of(const std::string& path, bool rate_given) {
  FileHeader h;
  const std::filesystem::path p(path);
  h.folder = p.parent_path().lexically_normal().string();
  h.stem = p.stem().string();
  if (lower_extension(path) != ".bvh") {
    return h;
  }
  try {
    const BvhFile bvh = read_bvh_header(path, rate_given);
    // Joints per ROOT: a ROOT starts a tree and the joints are depth-first.
    std::size_t largest = 0, current = 0;
    for (const BvhJoint& j : bvh.joints) {
      current = j.parent ? current + 1 : 1;
      largest = std::max(largest, current);
    }
    h.bvh = true;
    h.prop = largest >= 1 && largest <= kMaxPropParts;
    h.frames = bvh.frames;
    h.frame_time = bvh.frame_time;
  } catch (const std::exception&) {
    // A take of its own: loading it names the defect.
  }
  return h;
}

std::size_t common_prefix(const std::string& a, const std::string& b) {
  return static_cast<std::size_t>(
      std::mismatch(a.begin(), a.begin() + std::min(a.size(), b.size()), b.begin()).first -
      a.begin());
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

}  // namespace

std::vector<std::vector<std::string>> group_take_files(const std::vector<std::string>& paths,
                                                       bool rate_given) {
  // Read side by side: a batch over thousands of files reads all their headers first.
  std::vector<FileHeader> headers(paths.size());
  parallel_for(paths.size(), 0,
               [&](std::size_t i) { headers[i] = header_of(paths[i], rate_given); });
  std::vector<std::size_t> parent(paths.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const FileHeader& prop = headers[i];
    if (!prop.bvh || !prop.prop) {
      continue;
    }
    std::vector<std::size_t> partners;
    std::size_t best = 0;
    for (std::size_t k = 0; k < paths.size(); ++k) {
      const FileHeader& h = headers[k];
      if (!h.bvh || h.prop || h.folder != prop.folder || !same_take_length(h.frames, prop.frames) ||
          (!rate_given && !same_frame_rate(h.frame_time, prop.frame_time))) {
        continue;
      }
      const std::size_t shared = common_prefix(h.stem, prop.stem);
      if (partners.empty() || shared > best) {
        partners.clear();
        best = shared;
      }
      if (shared == best) {
        partners.push_back(k);
      }
    }
    for (const std::size_t k : partners) {
      parent[find_root(parent, k)] = find_root(parent, i);
    }
  }
  std::vector<std::vector<std::string>> groups;
  std::vector<std::size_t> group_of_root(paths.size(), paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::size_t r = find_root(parent, i);
    if (group_of_root[r] == paths.size()) {
      group_of_root[r] = groups.size();
      groups.emplace_back();
    }
    groups[group_of_root[r]].push_back(paths[i]);
  }
  return groups;
}

}  // namespace stillpoint
