#pragma once
// `stillpoint batch`: detection over many takes in parallel, one JSON line per take.

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "kernel/detection_settings.hpp"
#include "kernel/unit.hpp"

namespace stillpoint {

struct BatchOptions {
  std::vector<std::string> inputs;  // BVH files and folders (searched recursively for *.bvh)
  std::string output;               // JSON Lines file; empty: stdout
  std::size_t jobs = 0;             // 0: all cores
  std::size_t shard = 0;            // this shard, 0-based
  std::size_t shards = 1;           // number of shards
  std::optional<Unit> unit;
  std::optional<double> fps;  // LoadOptions::fps
  std::string clip;           // glTF and FBX: LoadOptions::clip
  // glTF and FBX: every clip a take of its own, one line each: the take as read by default,
  // then the take read with each clip it did not read (`--clip N`, N its number in the file).
  bool every_clip = false;
  // Files of one take found together (group_take_files: a prop's BVH file with the hands'
  // files); false: every file a take of its own.
  bool group_files = true;
  DetectionSettings settings;
};

// The takes of `inputs` (files as given; in folders, searched recursively, every take file,
// is_take_file), each the files of one take (group_take_files, or one file each
// without `group_files`), in a fixed order (sorted paths), then those of shard k of n: the
// i-th take belongs to shard i mod n. ASF skeletons given with AMC motions are no takes: an
// AMC take holds the ASF given from its folder, or the only one given. Throws InputError for
// a missing input. `rate_given`: --fps times every file, so grouping compares no rates.
std::vector<std::vector<std::string>> batch_takes(const std::vector<std::string>& inputs,
                                                  std::size_t shard, std::size_t shards,
                                                  bool group_files = true, bool rate_given = false);

// Runs every take, writes one line per take in take order (the detect JSON, or
// {"file": ..., "error": ...}, with "files" for a take of several, and "clip" for a clip
// read with every_clip), a progress bar on `err`
// when it is a terminal (`progress`), and a summary line on `err`. Returns 0, or 1 if any
// take failed.
int run_batch(const BatchOptions& options, std::ostream& out, std::ostream& err, bool progress);

}  // namespace stillpoint
