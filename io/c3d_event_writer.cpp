#include "io/c3d_event_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>

#include "io/c3d_file.hpp"
#include "io/input_error.hpp"

namespace stillpoint {

namespace {

constexpr std::size_t kBlock = 512;

// One entry of the parameter section as stored (c3d.org user guide, "The parameter
// section"): a group (id < 0) or a parameter of group -id's number (id > 0).
struct Entry {
  int id = 0;
  std::string name;   // upper case
  std::string bytes;  // the whole entry; its next-entry offset is written anew
  std::size_t name_length = 0;
  int type = 0;                   // parameters: -1 char, 1 byte, 2 int16, 4 float
  std::vector<std::size_t> dims;  // parameters
  std::size_t data = 0;           // parameters: where the values start in `bytes`
};

class Writer {
 public:
  Writer(std::string_view bytes, const std::string& path) : b_(bytes), path_(path) {}

  std::string with(const std::vector<C3dEventToWrite>& events) {
    const C3dFile before = parse_c3d(b_, path_);
    if (events.empty()) {
      return std::string(b_);  // nothing to add: the file as it is
    }
    if (!(before.rate > 0.0)) {
      fail(0, "a frame rate, expected one to time the events");
    }
    need(0, kBlock, "a 512-byte header");
    const std::size_t params = (u8(0) - 1) * kBlock;  // parse_c3d checked u8(0) >= 1
    if (u8(params + 3) != 84) {
      fail(params + 3, "an Intel (84) processor type, expected the only format written");
    }
    const std::size_t old_blocks = u8(params + 2);
    read_entries(params + 4);
    const std::size_t header_start = u16(16);
    // POINT:DATA_START, when it holds an int16 (parse_c3d takes it before the header's).
    Entry* data_start = find("POINT", "DATA_START");
    if (data_start != nullptr &&
        (data_start->type != 2 || data_start->bytes.size() < data_start->data + 2)) {
      data_start = nullptr;
    }
    const std::size_t start =
        data_start != nullptr ? static_cast<std::size_t>(std::max<int>(0, i16_of(*data_start, 0)))
                              : header_start;
    if (start == 0 || (start - 1) * kBlock < params + old_blocks * kBlock) {
      fail(16, "a data section after the parameter section's " + std::to_string(old_blocks) +
                   " blocks");
    }

    // The events the file has, with all that the seven arrays hold of them.
    const int group = event_group();
    const std::vector<std::string> contexts = strings(group, "CONTEXTS");
    const std::vector<std::string> labels = strings(group, "LABELS");
    const std::vector<std::string> descriptions = strings(group, "DESCRIPTIONS");
    const std::vector<double> times = numbers(group, "TIMES");
    const std::vector<double> icons = numbers(group, "ICON_IDS");
    const std::vector<double> flags = numbers(group, "GENERIC_FLAGS");
    const std::vector<double> used_value = numbers(group, "USED");
    const std::size_t used =
        std::min(used_value.empty() ? times.size() / 2
                                    : static_cast<std::size_t>(std::max(0.0, used_value[0])),
                 times.size() / 2);
    const std::size_t n = used + events.size();
    if (n > kMaxC3dEvents) {
      fail(0, std::to_string(n) + " events, expected at most " + std::to_string(kMaxC3dEvents) +
                  " (a C3D parameter's dimension is a byte)");
    }
    const auto at = [](const std::vector<std::string>& v, std::size_t k) {
      return k < v.size() ? v[k] : std::string();
    };
    std::vector<std::string> new_contexts, new_labels, new_descriptions;
    std::vector<float> new_times;
    std::vector<std::int16_t> new_icons, new_flags;
    for (std::size_t k = 0; k < used; ++k) {
      new_contexts.push_back(at(contexts, k));
      new_labels.push_back(at(labels, k));
      new_descriptions.push_back(at(descriptions, k));
      new_times.push_back(static_cast<float>(times[2 * k]));
      new_times.push_back(static_cast<float>(times[2 * k + 1]));
      new_icons.push_back(static_cast<std::int16_t>(k < icons.size() ? icons[k] : 0));
      new_flags.push_back(static_cast<std::int16_t>(k < flags.size() ? flags[k] : 0));
    }
    for (const C3dEventToWrite& e : events) {
      // Seconds from the capture's frame 1, as the reader takes them (take_loader.cpp).
      const double t = static_cast<double>(before.first_frame + e.frame - 1) / before.rate;
      const double minutes = std::floor(t / 60.0);
      if (!(std::abs(minutes) < 1e30)) {  // a float, and seconds below a minute, hold it
        std::ostringstream what;
        what << "an event time of " << t << " s at " << before.rate
             << " frames per second, expected one a C3D float holds";
        fail(20, what.str());
      }
      new_contexts.push_back(e.context);
      new_labels.push_back(e.label);
      new_descriptions.push_back(e.description);
      new_times.push_back(static_cast<float>(minutes));
      new_times.push_back(static_cast<float>(t - 60.0 * minutes));
      new_icons.push_back(0);
      new_flags.push_back(0);
    }
    const std::vector<std::string> replaced = {"USED",  "CONTEXTS", "LABELS",       "DESCRIPTIONS",
                                               "TIMES", "ICON_IDS", "GENERIC_FLAGS"};
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                  [&](const Entry& e) {
                                    return e.id == group &&
                                           std::find(replaced.begin(), replaced.end(), e.name) !=
                                               replaced.end();
                                  }),
                   entries_.end());
    const std::int16_t count = static_cast<std::int16_t>(n);
    entries_.push_back(parameter(group, "USED", 2, {}, raw(&count, 2)));
    entries_.push_back(text_parameter(group, "CONTEXTS", new_contexts));
    entries_.push_back(text_parameter(group, "LABELS", new_labels));
    entries_.push_back(text_parameter(group, "DESCRIPTIONS", new_descriptions));
    entries_.push_back(
        parameter(group, "TIMES", 4, {2, n}, raw(new_times.data(), 4 * new_times.size())));
    entries_.push_back(
        parameter(group, "ICON_IDS", 2, {n}, raw(new_icons.data(), 2 * new_icons.size())));
    entries_.push_back(
        parameter(group, "GENERIC_FLAGS", 2, {n}, raw(new_flags.data(), 2 * new_flags.size())));

    // The parameter section anew; the data moves by as many blocks as it grew.
    std::size_t size = 4;
    for (const Entry& e : entries_) {
      size += e.bytes.size();
    }
    const std::size_t blocks = std::max(old_blocks, (size + kBlock - 1) / kBlock);
    if (blocks > 255) {
      fail(params + 2,
           "a parameter section of " + std::to_string(blocks) + " blocks, expected at most 255");
    }
    const std::size_t shift = blocks - old_blocks;
    if (start + shift > 32767 || header_start + shift > 65535) {
      fail(16, "a data section beyond block 32767 once moved, expected it within");
    }
    if (data_start != nullptr) {
      set_i16(*find("POINT", "DATA_START"), static_cast<std::int16_t>(start + shift));
    }
    std::string section(b_.substr(params, 4));
    section[2] = static_cast<char>(blocks);
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      Entry& e = entries_[k];
      const std::size_t next = k + 1 < entries_.size() ? e.bytes.size() - 2 - e.name_length : 0;
      if (next > 32767) {
        fail(params,
             "a parameter of " + std::to_string(e.bytes.size()) + " bytes, expected at most 32767");
      }
      const std::int16_t v = static_cast<std::int16_t>(next);
      std::memcpy(&e.bytes[2 + e.name_length], &v, 2);
      section += e.bytes;
    }
    section.resize(blocks * kBlock, '\0');
    std::string out(b_.substr(0, params));
    const std::uint16_t header_block = static_cast<std::uint16_t>(header_start + shift);
    std::memcpy(&out[16], &header_block, 2);
    out += section;
    out += b_.substr(params + old_blocks * kBlock);
    check(before, parse_c3d(out, path_), events.size());
    return out;
  }

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw InputError(path_, 0,
                     "byte " + std::to_string(offset) + ": " + what + " (writing its events)");
  }
  void need(std::size_t at, std::size_t n, const char* what) const {
    if (at > b_.size() || n > b_.size() - at) {
      fail(at, std::string("the file ends, expected ") + what);
    }
  }
  std::size_t u8(std::size_t at) const {
    need(at, 1, "a byte");
    return static_cast<unsigned char>(b_[at]);
  }
  int i8(std::size_t at) const {
    need(at, 1, "a byte");
    return static_cast<signed char>(b_[at]);
  }
  std::size_t u16(std::size_t at) const {
    need(at, 2, "a 16-bit word");
    std::uint16_t v;
    std::memcpy(&v, b_.data() + at, 2);
    return v;
  }
  static std::int16_t i16_of(const Entry& e, std::size_t k) {
    std::int16_t v;
    std::memcpy(&v, e.bytes.data() + e.data + 2 * k, 2);
    return v;
  }
  static void set_i16(Entry& e, std::int16_t v) { std::memcpy(&e.bytes[e.data], &v, 2); }
  static std::string raw(const void* p, std::size_t n) {
    return std::string(static_cast<const char*>(p), n);
  }

  // The entries from `at` on, as parse_c3d reads them (it has read this file).
  void read_entries(std::size_t at) {
    for (std::size_t guard = 0; guard < 100000; ++guard) {
      need(at, 2, "a parameter entry");
      const std::size_t len = static_cast<std::size_t>(std::abs(i8(at)));
      const int id = i8(at + 1);
      if (len == 0 || id == 0) {
        break;
      }
      need(at + 2, len + 2, "a parameter name and offset");
      Entry e;
      e.id = id;
      e.name_length = len;
      e.name = std::string(b_.substr(at + 2, len));
      std::transform(e.name.begin(), e.name.end(), e.name.begin(),
                     [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
      const std::size_t offset_at = at + 2 + len;
      std::int16_t next;
      std::memcpy(&next, b_.data() + offset_at, 2);
      std::size_t end = 0;
      if (id < 0) {
        end = offset_at + 3 + u8(offset_at + 2);
      } else {
        const std::size_t q = offset_at + 2;
        e.type = i8(q);
        const std::size_t nd = u8(q + 1);
        std::size_t count = 1;
        for (std::size_t k = 0; k < nd; ++k) {
          e.dims.push_back(u8(q + 2 + k));
          count *= e.dims.back();
        }
        const std::size_t data = q + 2 + nd;
        const std::size_t data_bytes = count * static_cast<std::size_t>(std::abs(e.type));
        end = data + data_bytes + 1 + u8(data + data_bytes);
        e.data = data - at;
      }
      if (next > 0 && offset_at + static_cast<std::size_t>(next) < end) {
        fail(offset_at, "the next entry after the end of " + quote_bytes(e.name));
      }
      const std::size_t entry_end = next > 0 ? offset_at + static_cast<std::size_t>(next) : end;
      need(at, entry_end - at, "a whole parameter entry");
      e.bytes = std::string(b_.substr(at, entry_end - at));
      entries_.push_back(std::move(e));
      if (next <= 0) {
        break;
      }
      at = entry_end;
    }
  }

  // The number of group `name`; 0 for none.
  int group_number(const std::string& name) const {
    for (const Entry& e : entries_) {
      if (e.id < 0 && e.name == name) {
        return -e.id;
      }
    }
    return 0;
  }

  Entry* find(const std::string& group, const std::string& name) {
    const int g = group_number(group);
    for (Entry& e : entries_) {
      if (g != 0 && e.id == g && e.name == name) {
        return &e;
      }
    }
    return nullptr;
  }

  // The EVENT group's number, the group made when the file has none.
  int event_group() {
    if (const int g = group_number("EVENT"); g != 0) {
      return g;
    }
    int largest = 0;
    for (const Entry& e : entries_) {
      largest = std::max(largest, std::abs(e.id));
    }
    if (largest >= 127) {
      fail(0, "127 groups, expected room for an EVENT group");
    }
    Entry g;
    g.id = -(largest + 1);
    g.name = "EVENT";
    g.name_length = 5;
    g.bytes = std::string(1, 5) + static_cast<char>(g.id) + "EVENT" + std::string(2, '\0') +
              std::string(1, '\0');
    entries_.push_back(std::move(g));
    return largest + 1;
  }

  // A parameter entry of group `group`, without a description.
  static Entry parameter(int group, const std::string& name, int type,
                         const std::vector<std::size_t>& dims, const std::string& data) {
    Entry e;
    e.id = group;
    e.name = name;
    e.name_length = name.size();
    e.type = type;
    e.dims = dims;
    e.bytes = std::string(1, static_cast<char>(name.size())) + static_cast<char>(group) + name +
              std::string(2, '\0') + static_cast<char>(type) + static_cast<char>(dims.size());
    for (const std::size_t d : dims) {
      e.bytes += static_cast<char>(d);
    }
    e.data = e.bytes.size();
    e.bytes += data;
    e.bytes += '\0';
    return e;
  }

  // A character parameter of `values`, each padded with spaces to the longest (at least 1).
  static Entry text_parameter(int group, const std::string& name,
                              const std::vector<std::string>& values) {
    std::size_t width = 1;
    for (const std::string& v : values) {
      width = std::max(width, std::min<std::size_t>(v.size(), 255));
    }
    std::string data;
    for (const std::string& v : values) {
      std::string s = v.substr(0, width);
      s.resize(width, ' ');
      data += s;
    }
    return parameter(group, name, -1, {width, values.size()}, data);
  }

  // A character parameter's strings, trimmed; empty when absent.
  std::vector<std::string> strings(int group, const std::string& name) const {
    for (const Entry& e : entries_) {
      if (e.id != group || e.name != name || e.type != -1 || e.dims.empty()) {
        continue;
      }
      const std::size_t width = e.dims[0];
      std::size_t count = 1;
      for (std::size_t k = 1; k < e.dims.size(); ++k) {
        count *= e.dims[k];
      }
      std::vector<std::string> out;
      for (std::size_t k = 0; k < count && width > 0; ++k) {
        std::string s = e.bytes.substr(e.data + k * width, width);
        while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) {
          s.pop_back();
        }
        out.push_back(std::move(s));
      }
      return out;
    }
    return {};
  }

  // An int16 or float parameter's values (Intel); empty when absent.
  std::vector<double> numbers(int group, const std::string& name) const {
    for (const Entry& e : entries_) {
      if (e.id != group || e.name != name || (e.type != 2 && e.type != 4)) {
        continue;
      }
      std::size_t count = 1;
      for (const std::size_t d : e.dims) {
        count *= d;
      }
      std::vector<double> out;
      for (std::size_t k = 0; k < count; ++k) {
        if (e.type == 2) {
          out.push_back(i16_of(e, k));
        } else {
          float f;
          std::memcpy(&f, e.bytes.data() + e.data + 4 * k, 4);
          out.push_back(f);
        }
      }
      return out;
    }
    return {};
  }

  static bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), 8 * a.size()) == 0;
  }

  // The file written holds what the file read did, and the events after its own.
  void check(const C3dFile& before, const C3dFile& after, std::size_t added) const {
    const bool same =
        after.labels == before.labels && after.frames == before.frames &&
        after.first_frame == before.first_frame && after.rate == before.rate &&
        same_bits(after.positions, before.positions) &&
        after.plate_loads.size() == before.plate_loads.size() &&
        std::equal(before.plate_loads.begin(), before.plate_loads.end(), after.plate_loads.begin(),
                   same_bits) &&
        after.events.size() == before.events.size() + added &&
        std::equal(before.events.begin(), before.events.end(), after.events.begin(),
                   [](const C3dEvent& a, const C3dEvent& b) {
                     return a.context == b.context && a.label == b.label &&
                            std::abs(a.time - b.time) <= 1e-6 * std::max(1.0, std::abs(a.time));
                   });
    if (!same) {
      fail(0, "the same points and events once written, found others (not written)");
    }
  }

  std::string_view b_;
  const std::string& path_;
  std::vector<Entry> entries_;
};

}  // namespace

std::string c3d_with_events(std::string_view bytes, const std::string& path,
                            const std::vector<C3dEventToWrite>& events) {
  return Writer(bytes, path).with(events);
}

}  // namespace stillpoint
