#pragma once
// A C3D file with events added to its EVENT group (c3d.org, "The C3D File Format User Guide":
// EVENT:USED, CONTEXTS, LABELS, DESCRIPTIONS, TIMES, ICON_IDS and GENERIC_FLAGS), so that gait
// software (Vicon Nexus, Visual3D, Mokka) shows the foot strikes and foot offs stillpoint found
// beside the lab's own. Hand-written, as the reader (c3d_file.hpp): no Debian package writes
// C3D.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stillpoint {

struct C3dEventToWrite {
  std::string context;      // "Left", "Right", "General"
  std::string label;        // "Foot Strike", "Foot Off"
  std::string description;  // a line of text: who found it
  std::size_t frame = 0;    // the file's row: 0 is its first frame
};

// At most this many events in all: a C3D parameter's dimensions are bytes.
constexpr std::size_t kMaxC3dEvents = 255;

// The message (after "byte 0: ") of the read-back check's failure: the copy would not hold
// what the file does, which is a fault of the writer, never of the file.
constexpr std::string_view kC3dReadBackMismatch =
    "the same points and events once written, found others (not written)";

// The bytes of the C3D file `bytes` (read from `path`, named in messages) with `events` after
// the events it has, in the file's own processor format (Intel, DEC or MIPS). Its EVENT group
// (made when it has none) gets the seven arrays anew: its own events first, each with its
// context, label, description, time, icon and flag as they were (times, icons and flags byte
// for byte), then `events`, timed at the file's rate from its capture's first frame
// (EVENT:TIMES, minutes and seconds of the time's sign), with icon 0 and flag 0. Every other
// parameter and every byte of the
// data section are kept; the data section moves by whole 512-byte blocks when the parameter
// section grows, and the header's data block number and POINT:DATA_START (in its own type:
// a byte, an int16 read unsigned, a float) follow it. The existing events are those parse_c3d
// reads. The result is read back (parse_c3d) and checked to hold the same points on every
// frame and the events. With no events to add, the file as it is. Throws InputError naming
// `path` for a file it cannot read, and with events to add for one with no frame rate, or
// that would hold more than kMaxC3dEvents events or a data block number beyond what the
// header's word or DATA_START's type holds (65 535; 255 for a byte).
std::string c3d_with_events(std::string_view bytes, const std::string& path,
                            const std::vector<C3dEventToWrite>& events);

}  // namespace stillpoint
