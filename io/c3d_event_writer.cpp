#include "io/c3d_event_writer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>

#include "io/c3d_file.hpp"
#include "io/c3d_parameters.hpp"
#include "io/input_error.hpp"

namespace stillpoint {

namespace {

constexpr std::size_t kBlock = 512;

constexpr std::size_t kNotRead = static_cast<std::size_t>(-1);

// One entry of the parameter section to write (C3dParameterEntry says what it holds).
struct Entry {
  int id = 0;
  std::string name;   // upper case
  std::string bytes;  // the whole entry; its next-entry offset is written anew
  std::size_t name_length = 0;
  std::size_t data = 0;           // parameters: where the values start in `bytes`
  std::size_t source = kNotRead;  // its index in the file's entries; kNotRead when new
};

class Writer {
 public:
  Writer(std::string_view bytes, const std::string& path)
      : b_(bytes), words_{bytes, C3dProcessor::intel}, path_(path) {}

  std::string with(const std::vector<C3dEventToWrite>& events) {
    const C3dFile before = parse_c3d(b_, path_);
    if (events.empty()) {
      return std::string(b_);  // nothing to add: the file as it is
    }
    if (!(before.rate > 0.0)) {
      fail(0, "a frame rate, expected one to time the events");
    }
    // parse_c3d has checked the header, the section's first 4 bytes (a processor type of 84,
    // 85 or 86) and every entry.
    const std::size_t params = (words_.u8(0) - 1) * kBlock;
    words_.processor = static_cast<C3dProcessor>(words_.u8(params + 3) - 84);
    const std::size_t old_blocks = words_.u8(params + 2);
    read_entries(params + 4);
    // Where the data starts, as parse_c3d takes it: POINT:DATA_START, else the header's word.
    const std::size_t header_start = words_.u16(16);
    const C3dParameterEntry* data_start = file_->find("POINT", "DATA_START");
    const std::optional<std::size_t> data_start_value =
        data_start != nullptr ? c3d_count(words_, *data_start) : std::nullopt;
    const std::size_t start = data_start_value.value_or(header_start);
    if (start == 0 || (start - 1) * kBlock < params + old_blocks * kBlock) {
      fail(16, "a data section after the parameter section's " + std::to_string(old_blocks) +
                   " blocks");
    }

    // The events the file has, as parse_c3d reads them, with all that the seven arrays hold
    // of them.
    const int group = event_group();
    const std::vector<std::string> contexts = strings("CONTEXTS");
    const std::vector<std::string> labels = strings("LABELS");
    const std::vector<std::string> descriptions = strings("DESCRIPTIONS");
    const std::vector<double> times = numbers("TIMES");
    const std::vector<double> icons = numbers("ICON_IDS");
    const std::vector<double> flags = numbers("GENERIC_FLAGS");
    const C3dParameterEntry* used_entry = file_->find("EVENT", "USED");
    const std::size_t used =
        std::min(used_entry != nullptr ? c3d_count(words_, *used_entry).value_or(times.size() / 2)
                                       : times.size() / 2,
                 times.size() / 2);
    const std::size_t n = used + events.size();
    if (n > kMaxC3dEvents) {
      fail(0, std::to_string(n) + " events, expected at most " + std::to_string(kMaxC3dEvents) +
                  " (a C3D parameter's dimension is a byte)");
    }
    const auto at = [](const std::vector<std::string>& v, std::size_t k) {
      return k < v.size() ? v[k] : std::string();
    };
    // The file's own events' times, icons and flags keep their bytes when the array is of
    // the type written (floats for times, int16 for the others); otherwise their values are
    // written in that type (an icon that is no int16 as 0).
    const std::string_view time_bytes = array_bytes("TIMES", 4);
    const std::string_view icon_bytes = array_bytes("ICON_IDS", 2);
    const std::string_view flag_bytes = array_bytes("GENERIC_FLAGS", 2);
    const auto word_of = [&](std::string_view stored, const std::vector<double>& values,
                             std::size_t k) {
      if (2 * k + 2 <= stored.size()) {
        return std::string(stored.substr(2 * k, 2));
      }
      const double v = k < values.size() ? values[k] : 0.0;
      const bool int16 = v >= -32768.0 && v <= 32767.0;
      return c3d_word(words_.processor,
                      static_cast<std::uint16_t>(int16 ? static_cast<std::int16_t>(v) : 0));
    };
    std::vector<std::string> new_contexts, new_labels, new_descriptions;
    std::string new_times, new_icons, new_flags;
    for (std::size_t k = 0; k < used; ++k) {
      new_contexts.push_back(at(contexts, k));
      new_labels.push_back(at(labels, k));
      new_descriptions.push_back(at(descriptions, k));
      new_times += time_bytes.empty()
                       ? c3d_float(words_.processor, static_cast<float>(times[2 * k])) +
                             c3d_float(words_.processor, static_cast<float>(times[2 * k + 1]))
                       : std::string(time_bytes.substr(8 * k, 8));
      new_icons += word_of(icon_bytes, icons, k);
      new_flags += word_of(flag_bytes, flags, k);
    }
    for (const C3dEventToWrite& e : events) {
      // Seconds from the capture's frame 1, as the reader takes them (take_loader.cpp).
      // (A file may number its first frame 0: that frame is then 1 / rate before frame 1.)
      const double t =
          (static_cast<double>(before.first_frame) + static_cast<double>(e.frame) - 1.0) /
          before.rate;
      const double minutes = std::trunc(t / 60.0);  // seconds of the sign of t, below 60
      if (!(std::abs(minutes) < 1e30)) {            // a float, and seconds below a minute, hold it
        std::ostringstream what;
        what << "an event time of " << t << " s at " << before.rate
             << " frames per second, expected one a C3D float holds";
        fail(20, what.str());
      }
      new_contexts.push_back(e.context);
      new_labels.push_back(e.label);
      new_descriptions.push_back(e.description);
      new_times += c3d_float(words_.processor, static_cast<float>(minutes));
      new_times += c3d_float(words_.processor, static_cast<float>(t - 60.0 * minutes));
      new_icons += c3d_word(words_.processor, 0);
      new_flags += c3d_word(words_.processor, 0);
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
    entries_.push_back(
        parameter(group, "USED", 2, {}, c3d_word(words_.processor, static_cast<std::uint16_t>(n))));
    entries_.push_back(text_parameter(group, "CONTEXTS", new_contexts));
    entries_.push_back(text_parameter(group, "LABELS", new_labels));
    entries_.push_back(text_parameter(group, "DESCRIPTIONS", new_descriptions));
    entries_.push_back(parameter(group, "TIMES", 4, {2, n}, new_times));
    entries_.push_back(parameter(group, "ICON_IDS", 2, {n}, new_icons));
    entries_.push_back(parameter(group, "GENERIC_FLAGS", 2, {n}, new_flags));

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
    if (header_start + shift > 65535) {
      fail(16, "the header's data block " + std::to_string(header_start) + " moved by " +
                   std::to_string(shift) + ", expected one a 16-bit word holds");
    }
    if (data_start_value) {
      moved_data_start(*data_start, start + shift);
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
      e.bytes.replace(2 + e.name_length, 2,
                      c3d_word(words_.processor, static_cast<std::uint16_t>(next)));
      section += e.bytes;
    }
    section.resize(blocks * kBlock, '\0');
    std::string out(b_.substr(0, params));
    out.replace(16, 2,
                c3d_word(words_.processor, static_cast<std::uint16_t>(header_start + shift)));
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
  // The bytes of EVENT array `name` when the file has it of type `type`; empty otherwise.
  std::string_view array_bytes(const std::string& name, int type) const {
    const C3dParameterEntry* p = file_->find("EVENT", name);
    return p != nullptr && p->type == type ? b_.substr(p->data, p->bytes) : std::string_view();
  }

  // POINT:DATA_START (entry `p` of the file) set to `block`, in its own type.
  void moved_data_start(const C3dParameterEntry& p, std::size_t block) {
    const auto e = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& x) {
      return x.source == static_cast<std::size_t>(&p - file_->entries().data());
    });
    assert(e != entries_.end());
    const std::size_t most = p.type == 1 ? 255 : p.type == 2 ? 65535 : std::size_t{1} << 24;
    if (block > most) {
      fail(p.data, "POINT:DATA_START moved to block " + std::to_string(block) +
                       ", expected one its type holds (at most " + std::to_string(most) + ")");
    }
    if (p.type == 1) {
      e->bytes[e->data] = static_cast<char>(block);
    } else if (p.type == 2) {
      e->bytes.replace(e->data, 2, c3d_word(words_.processor, static_cast<std::uint16_t>(block)));
    } else {  // exact: at most 2^24
      e->bytes.replace(e->data, 4, c3d_float(words_.processor, static_cast<float>(block)));
    }
  }

  // The file's entries from `at` on, with the bytes each spans: up to the next entry, or to
  // the end of its description (a length byte and that many characters) for the last.
  void read_entries(std::size_t at) {
    file_.emplace(words_, at, path_);
    const std::vector<C3dParameterEntry>& all = file_->entries();
    for (std::size_t k = 0; k < all.size(); ++k) {
      const C3dParameterEntry& p = all[k];
      const std::size_t description = p.id < 0 ? p.next_at + 2 : p.data + p.bytes;
      need(description, 1, "a description length");
      const std::size_t end = description + 1 + words_.u8(description);
      const std::size_t next = p.next_at + static_cast<std::size_t>(std::max(0, p.next));
      if (p.next > 0 && next < end) {
        fail(p.next_at, "the next entry after the end of " + quote_bytes(p.name));
      }
      const std::size_t entry_end = p.next > 0 ? next : end;
      need(p.start, entry_end - p.start, "a whole parameter entry");
      Entry e;
      e.id = p.id;
      e.name = p.name;
      e.name_length = p.name_length();
      e.data = p.data - p.start;
      e.bytes = std::string(b_.substr(p.start, entry_end - p.start));
      e.source = k;
      entries_.push_back(std::move(e));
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

  // EVENT parameter `name`'s strings or numbers, as parse_c3d reads them; empty when absent.
  std::vector<std::string> strings(const std::string& name) const {
    const C3dParameterEntry* p = file_->find("EVENT", name);
    return p == nullptr ? std::vector<std::string>{} : c3d_strings(words_, *p);
  }
  std::vector<double> numbers(const std::string& name) const {
    const C3dParameterEntry* p = file_->find("EVENT", name);
    return p == nullptr ? std::vector<double>{} : c3d_numbers(words_, *p);
  }

  static bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), 8 * a.size()) == 0);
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
      fail(0, std::string(kC3dReadBackMismatch));
    }
  }

  std::string_view b_;
  C3dWords words_;
  const std::string& path_;
  std::optional<C3dParameters> file_;  // the file's entries, as read
  std::vector<Entry> entries_;         // the entries to write
};

}  // namespace

std::string c3d_with_events(std::string_view bytes, const std::string& path,
                            const std::vector<C3dEventToWrite>& events) {
  return Writer(bytes, path).with(events);
}

}  // namespace stillpoint
