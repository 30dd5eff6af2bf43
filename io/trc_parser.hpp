#pragma once
// TRC (Track Row Column) marker files, the text format of OpenSim and of Motion Analysis's
// Cortex, read into the form of a C3D file's markers (C3dFile), so that the markers of either
// become a take's objects the same way (c3d_objects).
//
// Hand-written: no Debian package reads TRC (OpenSim is not packaged), and the format is five
// header lines and a table:
//   PathFileType  4  (X/Y/Z)  walk.trc
//   DataRate  CameraRate  NumFrames  NumMarkers  Units  OrigDataRate  ...
//   100  100  493  41  mm  100  ...
//   Frame#  Time  LASI  <tab>  <tab>  RASI ...
//          X1  Y1  Z1  X2  Y2  Z2 ...
//   (blank lines)
//   1  0.000  x y z  x y z ...
// Cells are separated by tabs (an empty cell is a marker not seen), or, in a line without
// tabs, by spaces.

#include <string>
#include <string_view>

#include "io/c3d_file.hpp"

namespace stillpoint {

// Parses the text of a TRC file (LF, CRLF or CR line ends; a UTF-8 byte order mark skipped). `path`
// is used in error messages only. The result has:
// - labels: the marker names of the fourth line, trimmed, in order; a marker the line does
//   not name (NumMarkers counts more) is "marker<N>", 1-based;
// - rate: DataRate (CameraRate when DataRate is absent), frames per second; with
//   `rate_given` (the caller times the frames, --fps), also 0, as written;
// - units: Units as written; first_frame: the first row's Frame#; frames: NumFrames;
// - positions: NaN where a marker is not seen (its cells empty, NaN, or beyond
//   kMaxCoordinate, or missing from a short row); up: zero (a TRC file does not say).
// Throws InputError naming the path, the line and what was expected: a missing or malformed
// header value, a name line with more names than NumMarkers, a row with more coordinates than
// NumMarkers' or a cell that is no number, frame numbers that do not follow one another, or
// a row count other than NumFrames. Never allocates more than the text's size can hold.
C3dFile parse_trc(std::string_view text, const std::string& path, bool rate_given = false);

// Reads and parses a TRC file. Throws InputError when it cannot be read or is malformed.
C3dFile read_trc(const std::string& path, bool rate_given = false);

}  // namespace stillpoint
