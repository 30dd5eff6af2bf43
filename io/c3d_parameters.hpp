#pragma once
// The parameter section of a C3D file as stored (c3d.org, "The C3D File Format User Guide",
// "The parameter section"): its words, its entries and where each lies, and the values of
// one entry. Shared by the reader (c3d_parser.cpp), which looks parameters up by name, and
// the event writer (c3d_event_writer.cpp), which copies entries and rewrites some, so that
// both see the same parameters with the same values.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stillpoint {

enum class C3dProcessor { intel, dec, mips };  // the section header's 84, 85, 86

// The words of a C3D file's bytes as its processor writes them: Intel little-endian, MIPS
// big-endian, DEC little-endian 16-bit words with VAX F-floats. Reading outside `bytes` is a
// broken invariant: callers check the bounds first.
struct C3dWords {
  std::string_view bytes;
  C3dProcessor processor = C3dProcessor::intel;

  int u8(std::size_t at) const;
  int i8(std::size_t at) const;
  std::uint16_t u16(std::size_t at) const;
  std::int16_t i16(std::size_t at) const;
  double f32(std::size_t at) const;
};

// The bytes of a 16-bit word and of a float as `processor` writes them: the inverses of
// C3dWords::u16 (and i16, for the word's bits) and C3dWords::f32. A DEC float is `v` as a
// VAX F-float, which holds no infinity, NaN or subnormal: `v` must be a normal float of
// magnitude below 2^126, or 0.
std::string c3d_word(C3dProcessor processor, std::uint16_t v);
std::string c3d_float(C3dProcessor processor, float v);

// One entry: a group (id < 0, its number -id) or a parameter of group number id (id > 0).
struct C3dParameterEntry {
  int id = 0;
  std::string name;         // upper case
  std::size_t start = 0;    // byte offset of the entry (its name length)
  std::size_t next_at = 0;  // byte offset of its signed 16-bit offset to the next entry
  int next = 0;             // that offset, counted from next_at; not positive for the last
  // Parameters only:
  int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
  std::vector<std::size_t> dims;
  std::size_t data = 0;  // byte offset of the values
  // Their size: the product of the dimensions times |type| (the product held just beyond the
  // file's size, where the walk fails, so that it never wraps round).
  std::size_t bytes = 0;

  std::size_t name_length() const { return next_at - start - 2; }
};

// "FILE: at byte AT: expected EXPECTED", thrown as InputError: how the C3D reader and the
// parameter walk word a malformed file.
[[noreturn]] void fail_c3d(const std::string& path, std::size_t at, const std::string& expected);

// The entries from byte `at` on (just after the section's 4-byte header), in file order: up to
// one whose name length or id is 0 or whose next offset is not positive, at most 100 000.
// Throws as fail_c3d when an entry, its name, type, dimensions or values run past the end of
// the bytes, or a type is not -1, 1, 2 or 4.
std::vector<C3dParameterEntry> c3d_parameter_entries(const C3dWords& words, std::size_t at,
                                                     const std::string& path);

// The entries of a parameter section, looked up by group and parameter name.
class C3dParameters {
 public:
  // The entries from byte `at` on, as c3d_parameter_entries reads them (and throws).
  C3dParameters(const C3dWords& words, std::size_t at, const std::string& path);

  const std::vector<C3dParameterEntry>& entries() const { return entries_; }

  // Parameter `name` of group `group` (both upper case), nullptr when none: of several, the
  // last in the file; a group is named by its last group entry, and a parameter of a group
  // number no group entry names is in none.
  const C3dParameterEntry* find(const std::string& group, const std::string& name) const;

 private:
  std::vector<C3dParameterEntry> entries_;
  std::map<std::string, std::size_t> index_;  // "GROUP:NAME" to its entry
};

// A count (POINT:USED, DATA_START, FRAMES, EVENT:USED...): an int16 read unsigned, as
// counts are written, a byte, or a float in [0, 4e9) truncated; none when the parameter holds
// no value or is characters.
std::optional<std::size_t> c3d_count(const C3dWords& words, const C3dParameterEntry& p);

// `s` without the spaces, tabs and NULs at its ends, as C3D pads its strings.
std::string c3d_trimmed(std::string_view s);

// A character array's strings, trimmed (c3d_trimmed): dims[0]
// characters each, dims[1] of them (fewer when the values hold fewer: dims 8 x 6 x 0 hold
// none). Empty for another type.
std::vector<std::string> c3d_strings(const C3dWords& words, const C3dParameterEntry& p);

// An int16 or float array's values, in order; empty for another type.
std::vector<double> c3d_numbers(const C3dWords& words, const C3dParameterEntry& p);

}  // namespace stillpoint
