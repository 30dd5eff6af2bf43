#pragma once
// The 3D points of one C3D file (c3d.org, "The C3D File Format User Guide"), as written:
// labels, rate, unit and positions, in double precision.
//
// Hand-written: no Debian package reads C3D (ezc3d and btk are not packaged), and only the
// header, the parameter section and the point data are needed (analog data is skipped).
// Intel, DEC and MIPS processor formats, integer and floating-point data.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stillpoint {

// An event the file labels (EVENT group), as gait labs write them: "Left" "Foot Strike".
struct C3dEvent {
  std::string context;  // EVENT:CONTEXTS, trimmed ("Left", "Right", "General")
  std::string label;    // EVENT:LABELS, trimmed ("Foot Strike", "Foot Off")
  double time = 0.0;    // EVENT:TIMES, seconds since the capture's start (its frame 1)
};

struct C3dFile {
  std::string path;
  // POINT:LABELS, then LABELS2, LABELS3... trimmed, one per point; a point without a label is
  // "point<N>" (1-based).
  std::vector<std::string> labels;
  // Labels the file lists under POINT:ANGLES, FORCES, MOMENTS, POWERS, SCALARS or
  // MODELED_MARKERS: model outputs stored as points (joint angles in degrees, virtual joint
  // centres...), not markers.
  std::vector<std::string> derived;
  std::size_t first_frame = 1;  // the file's number of its first frame
  std::size_t frames = 0;
  double rate = 0.0;  // frames per second, > 0; 0 only when read with the rate given
  std::string units;  // POINT:UNITS as written, trimmed ("mm" when absent)
  // The world's up axis, from POINT:Y_SCREEN (the axis displayed upwards: "+Z" is 0 0 1);
  // zero when absent or not one of +X, -X, +Y, -Y, +Z, -Z.
  std::array<double, 3> up{0.0, 0.0, 0.0};
  // frames x points x 3, row-major, file units; NaN where the file marks a point invalid
  // (negative residual) on that frame.
  std::vector<double> positions;
  // Per force plate of FORCE_PLATFORM (types 1 to 3, whose channels give the vertical force
  // directly, and 4, whose six channels give it through the third row of CAL_MATRIX), per
  // frame: the mean of |Fz| over the frame's analog samples, in the analog channels' unit
  // (N), with ANALOG:OFFSET, SCALE and GEN_SCALE applied. A plate whose channels are missing
  // or of another type is left out (`plate_numbers` says which are in).
  std::vector<std::vector<double>> plate_loads;
  std::vector<std::size_t> plate_numbers;  // 1-based, in FORCE_PLATFORM order
  // The first EVENT:USED events of EVENT:TIMES (minutes and seconds per event), in file
  // order; an event whose time is not a finite number of seconds is left out.
  std::vector<C3dEvent> events;

  std::size_t points() const { return labels.size(); }
  const double* at(std::size_t frame, std::size_t point) const {
    return positions.data() + 3 * (frame * labels.size() + point);
  }
};

// Parses the bytes of a C3D file. `path` is used in error messages only. Throws InputError
// naming the path, the byte offset and what was expected; never reads outside `bytes` and
// never allocates more than the file's own size can hold. The frame rate (the header's, or
// POINT:RATE when the header's is not positive) is positive, or, with `rate_given` (the caller
// times the frames, --fps), also 0, as written.
C3dFile parse_c3d(std::string_view bytes, const std::string& path, bool rate_given = false);

// Reads and parses a C3D file. Throws InputError when it cannot be read or is malformed.
C3dFile read_c3d(const std::string& path, bool rate_given = false);

}  // namespace stillpoint
