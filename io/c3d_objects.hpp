#pragma once
// The objects of a take from the markers of a C3D file.

#include <cstddef>
#include <vector>

#include "io/c3d_file.hpp"
#include "kernel/take.hpp"

namespace stillpoint {

// The largest spread of a marker-to-marker distance in a rigid cluster, metres: its 99th
// percentile over the frames where both markers are seen, from the median distance. Markers
// glued to a box spread 1 to 2 mm; markers on skin over bones and joints, centimetres.
constexpr double kRigidClusterSpread = 0.005;

// Objects from the markers of `file` (positions in its units, file index `file_index`):
// - the markers of one group (labels "group:marker", Vicon's subject prefix; without a colon,
//   labels that differ only in a trailing number or last "_part": "Box_1", "Box_2") whose distances
//   stay fixed within kRigidClusterSpread (converted with metres_per_unit), at least three
//   not on one line, form one rigid object named after the group, a prop (when up to a
//   quarter of the group's markers do not keep their distances, a marker come loose, the
//   others do, and the loose ones are markers of their own): its pose is the
//   least-squares rigid motion (Kabsch) of its markers from their positions on the first
//   frame where all are seen, its origin their centroid there, its zone their positions;
// - every other marker is an object of its own without orientation (identity rotation: its
//   stillness is that of a point, reported as rigid against the world) and with the marker
//   as its zone; a prop when its subject (the label before a colon) has one or two markers
//   (two that keep their distance within kRigidClusterSpread) and at least three markers of
//   the file's other subjects are no cluster's (a person): a ball tracked beside the person
//   ("Ball:Ball1"), held when its point stays still in a hand segment's frame (a point
//   constraint); not a prop otherwise.
// Points the file lists as model outputs (C3dFile::derived) and markers never seen are left
// out. Frames where a marker is not seen are filled by linear interpolation between the
// frames where it is (held before the first and after the last); a cluster's pose on a frame
// with fewer than three of its markers seen is interpolated likewise (rotation by slerp).
std::vector<Object> c3d_objects(const C3dFile& file, std::size_t file_index,
                                double metres_per_unit);

}  // namespace stillpoint
