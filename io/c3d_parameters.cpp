#include "io/c3d_parameters.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "io/input_error.hpp"
#include "kernel/ascii.hpp"

namespace stillpoint {

int C3dWords::u8(std::size_t at) const {
  assert(at < bytes.size());
  return static_cast<unsigned char>(bytes[at]);
}

int C3dWords::i8(std::size_t at) const {
  assert(at < bytes.size());
  return static_cast<signed char>(bytes[at]);
}

std::uint16_t C3dWords::u16(std::size_t at) const {
  const auto lo = static_cast<std::uint16_t>(u8(at)), hi = static_cast<std::uint16_t>(u8(at + 1));
  return processor == C3dProcessor::mips ? static_cast<std::uint16_t>(lo << 8 | hi)
                                         : static_cast<std::uint16_t>(hi << 8 | lo);
}

std::int16_t C3dWords::i16(std::size_t at) const {
  return static_cast<std::int16_t>(u16(at));
}

double C3dWords::f32(std::size_t at) const {
  std::uint32_t bits = 0;
  const auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(u8(at + k)); };
  if (processor == C3dProcessor::mips) {
    bits = byte(0) << 24 | byte(1) << 16 | byte(2) << 8 | byte(3);
  } else if (processor == C3dProcessor::dec) {
    // VAX F-float: the two 16-bit halves swapped, and an exponent bias 2 more than IEEE's.
    bits = byte(1) << 24 | byte(0) << 16 | byte(3) << 8 | byte(2);
  } else {
    bits = byte(3) << 24 | byte(2) << 16 | byte(1) << 8 | byte(0);
  }
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return processor == C3dProcessor::dec ? static_cast<double>(f) / 4.0 : static_cast<double>(f);
}

std::string c3d_word(C3dProcessor processor, std::uint16_t v) {
  const char lo = static_cast<char>(v & 0xff), hi = static_cast<char>(v >> 8);
  return processor == C3dProcessor::mips ? std::string{hi, lo} : std::string{lo, hi};
}

std::string c3d_float(C3dProcessor processor, float v) {
  assert(processor != C3dProcessor::dec || v == 0.0f ||
         (std::isnormal(v) && std::abs(v) < 0x1p126f));
  // DEC: the value times 4 (the exponent bias 2 more), exact for the floats asserted.
  const float stored = processor == C3dProcessor::dec ? v * 4.0f : v;
  std::uint32_t bits = 0;
  std::memcpy(&bits, &stored, sizeof bits);
  const auto byte = [&](int shift) { return static_cast<char>((bits >> shift) & 0xff); };
  if (processor == C3dProcessor::mips) {
    return {byte(24), byte(16), byte(8), byte(0)};
  }
  if (processor == C3dProcessor::dec) {
    return {byte(16), byte(24), byte(0), byte(8)};
  }
  return {byte(0), byte(8), byte(16), byte(24)};
}

void fail_c3d(const std::string& path, std::size_t at, const std::string& expected) {
  throw InputError(path, 0, "at byte " + std::to_string(at) + ": expected " + expected);
}

std::vector<C3dParameterEntry> c3d_parameter_entries(const C3dWords& words, std::size_t at,
                                                     const std::string& path) {
  const std::size_t size = words.bytes.size();
  const auto need = [&](std::size_t from, std::size_t n, const std::string& what) {
    if (from > size || n > size - from) {
      fail_c3d(path, from,
               what + ", found the end of the file (" + std::to_string(size) + " bytes)");
    }
  };
  std::vector<C3dParameterEntry> out;
  for (std::size_t guard = 0; guard < 100000; ++guard) {
    need(at, 2, "a parameter entry");
    const std::size_t len = static_cast<std::size_t>(std::abs(words.i8(at)));
    C3dParameterEntry e;
    e.id = words.i8(at + 1);
    if (len == 0 || e.id == 0) {
      break;
    }
    need(at + 2, len + 2, "a parameter name and offset");
    e.name = std::string(words.bytes.substr(at + 2, len));
    std::transform(e.name.begin(), e.name.end(), e.name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    e.start = at;
    e.next_at = at + 2 + len;
    e.next = words.i16(e.next_at);
    if (e.id > 0) {
      const std::size_t q = e.next_at + 2;
      need(q, 2, "a parameter's type and dimension count");
      e.type = words.i8(q);
      if (e.type != -1 && e.type != 1 && e.type != 2 && e.type != 4) {
        fail_c3d(path, q,
                 "a parameter type of -1, 1, 2 or 4 for " + quote_bytes(e.name) + ", found " +
                     std::to_string(e.type));
      }
      const std::size_t ndims = static_cast<std::size_t>(words.u8(q + 1));
      need(q + 2, ndims, "the dimensions of " + quote_bytes(e.name));
      std::size_t count = 1;
      for (std::size_t k = 0; k < ndims; ++k) {
        e.dims.push_back(static_cast<std::size_t>(words.u8(q + 2 + k)));
        // Held just beyond the file's size, so that 255 dimensions of 255 do not wrap round;
        // a later 0 still leaves no values.
        count = std::min(count * e.dims.back(), size + 1);
      }
      e.data = q + 2 + ndims;
      e.bytes = count * static_cast<std::size_t>(std::abs(e.type));
      need(e.data, e.bytes, "the data of " + quote_bytes(e.name));
    }
    const bool last = e.next <= 0;
    at = e.next_at + static_cast<std::size_t>(std::max(0, e.next));
    out.push_back(std::move(e));
    if (last) {
      break;
    }
  }
  return out;
}

C3dParameters::C3dParameters(const C3dWords& words, std::size_t at, const std::string& path)
    : entries_(c3d_parameter_entries(words, at, path)) {
  std::map<int, std::string> group_names;
  for (const C3dParameterEntry& e : entries_) {
    if (e.id < 0) {
      group_names[-e.id] = e.name;
    }
  }
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const auto g = entries_[k].id > 0 ? group_names.find(entries_[k].id) : group_names.end();
    if (g != group_names.end()) {
      index_[g->second + ":" + entries_[k].name] = k;
    }
  }
}

const C3dParameterEntry* C3dParameters::find(const std::string& group,
                                             const std::string& name) const {
  const auto it = index_.find(group + ":" + name);
  return it == index_.end() ? nullptr : &entries_[it->second];
}

std::optional<std::size_t> c3d_count(const C3dWords& words, const C3dParameterEntry& p) {
  if (p.bytes == 0) {
    return std::nullopt;
  }
  if (p.type == 2) {
    return static_cast<std::size_t>(words.u16(p.data));
  }
  if (p.type == 1) {
    return static_cast<std::size_t>(words.u8(p.data));
  }
  if (p.type == 4) {
    const double v = words.f32(p.data);
    if (v >= 0.0 && v < 4e9) {
      return static_cast<std::size_t>(v);
    }
  }
  return std::nullopt;
}

std::string c3d_trimmed(std::string_view s) {
  return std::string(trim_blank(s, [](char c) { return c == ' ' || c == '\0' || c == '\t'; }));
}

std::vector<std::string> c3d_strings(const C3dWords& words, const C3dParameterEntry& p) {
  std::vector<std::string> out;
  if (p.type != -1 || p.dims.empty() || p.dims[0] == 0) {
    return out;
  }
  const std::size_t width = p.dims[0];
  const std::size_t count =
      std::min(p.dims.size() > 1 ? p.dims[1] : std::size_t{1}, p.bytes / width);
  for (std::size_t k = 0; k < count; ++k) {
    out.push_back(c3d_trimmed(words.bytes.substr(p.data + k * width, width)));
  }
  return out;
}

std::vector<double> c3d_numbers(const C3dWords& words, const C3dParameterEntry& p) {
  std::vector<double> out;
  if (p.type != 2 && p.type != 4) {
    return out;
  }
  const std::size_t size = static_cast<std::size_t>(p.type);
  for (std::size_t k = 0; k < p.bytes / size; ++k) {
    out.push_back(p.type == 4 ? words.f32(p.data + 4 * k)
                              : static_cast<double>(words.i16(p.data + 2 * k)));
  }
  return out;
}

}  // namespace stillpoint
