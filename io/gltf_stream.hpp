#pragma once
// The byte stream by which the stillpoint-gltf helper hands a glTF take to stillpoint
// (gltf_reader.hpp): a GltfTake, or the InputError that reading it raised.
//
// Layout (little-endian, as the machine writes it: both ends are the same build): the magic
// "stillpoint-gltf/5\n", then a status byte. Status 0, a take: frames (u64), frame_time
// (f64), metres_per_unit (f64), unit_reason (u64 length, bytes), up (3 f64), moving_channels
// and sparse_channels (u64 each, the second at most the first), the clip count
// (u64) and per clip its name (u64 length, bytes) and whether it was read (u8), the object
// count (u64), then per object its name (u64 length, bytes), parent (u64, all ones for
// none), prop (u8: 1 prop, 2 prop_from_file), zone points (u64 count, 3 f64 each), the
// index of its point in its parent's zone (u64, all ones for none) and one pose per frame
// (9 f64 of the rotation, column-major, then 3 f64 of the translation). Status 1, an error:
// line (u64), message (u64 length, bytes). Doubles travel as their bytes: nothing is rounded.

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

#include "io/gltf_reader.hpp"
#include "io/input_error.hpp"

namespace stillpoint {

void write_gltf_stream(std::ostream& out, const GltfTake& take);
void write_gltf_stream_error(std::ostream& out, const InputError& error);

// Decodes `bytes` read from the helper for `path`: the take, or throws the InputError it
// carries (naming `path`). Throws InputError naming `path` for a stream that is truncated or
// malformed; counts are checked against the bytes left before anything is allocated.
GltfTake read_gltf_stream(std::string_view bytes, const std::string& path);

}  // namespace stillpoint
