#pragma once
// Which take files of a folder form one take: a prop recorded in a BVH file of its own beside
// the hands or the body that handle it (ManipNet writes mug1.bvh, leftHand.bvh and
// rightHand.bvh for one take).

#include <string>
#include <vector>

namespace stillpoint {

// `paths` grouped into takes, each group in the order of `paths`, the groups in the order of
// their first file. A prop file is a BVH file every ROOT of which has at most kMaxPropParts
// joints (take.hpp: a mug, a ball, a box and its lid). It joins the BVH files of its folder
// that are not prop files, have its frame rate (same_frame_rate) and a frame count one take
// may have beside its own (same_take_length: equal, or within 1 %), and, among those, share
// the longest beginning of their file names with its own: "mug1_object.bvh" goes with
// "mug1_leftHand.bvh" and "mug1_rightHand.bvh", not with "mug2_leftHand.bvh" of the same
// length; in a folder per take ("mug1.bvh", "leftHand.bvh") with all of them. Props joined to the
// same files are one take. Every other file is a take of its own, as are files whose header cannot
// be read (loading them reports why). With `rate_given` (--fps times every file), frame rates
// are not compared.
std::vector<std::vector<std::string>> group_take_files(const std::vector<std::string>& paths,
                                                       bool rate_given = false);

}  // namespace stillpoint
