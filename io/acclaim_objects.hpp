#pragma once
// Forward kinematics of an Acclaim skeleton (ASF) and motion (AMC) into take objects.

#include <cstddef>
#include <vector>

#include "io/acclaim_file.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

// One object per bone, after one for the root ("root"), in skeleton order (parents first),
// with world poses for every frame of `motion` (io/acclaim_file.hpp gives the conventions).
// A bone's object has its origin at the bone's start and, at rest, the skeleton's axes; its
// zone is the bone from start to end (the root's, its position). Object::file is
// `file_index`; parents index into the returned vector.
std::vector<Object> acclaim_objects(const AsfSkeleton& skeleton, const AmcMotion& motion,
                                    std::size_t file_index);

}  // namespace stillpoint
