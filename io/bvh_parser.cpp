// BVH text parser (see bvh_file.hpp for why it is hand-written).
// Grammar: HIERARCHY (ROOT name { body })+ MOTION Frames: N Frame Time: t, then N lines of
// channel_count numbers. body: OFFSET x y z, CHANNELS n names, JOINT name { body },
// End Site { OFFSET x y z }, in any order, OFFSET required.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>

#include "io/bvh_file.hpp"
#include "io/coordinate_limit.hpp"
#include "io/decimal.hpp"
#include "io/file_bytes.hpp"
#include "io/input_error.hpp"
#include "kernel/ascii.hpp"
#include "kernel/parallel_for.hpp"
#include "kernel/take.hpp"

namespace stillpoint {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}
bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& path, std::size_t threads, bool rate_given)
      : p_(text.data()),
        end_(text.data() + text.size()),
        path_(path),
        threads_(threads),
        rate_given_(rate_given) {}

  // The whole file, or with values = false its hierarchy and motion header only.
  BvhFile parse(bool values = true) {
    BvhFile file;
    file.path = path_;
    check_not_binary();
    if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) {
      p_ += 3;  // UTF-8 byte order mark
    }
    std::string_view tok = next();
    if (tok.empty()) {
      fail(0, "empty file, expected a BVH file starting with HIERARCHY");
    }
    if (!ascii_iequals(tok, "HIERARCHY")) {
      fail(tok_line_, "expected HIERARCHY at the start of a BVH file, found " + quote_bytes(tok));
    }
    parse_hierarchy(file);
    parse_motion_header(file);
    if (!values) {
      return file;
    }
    if (!parse_values_in_parallel(file)) {
      parse_values(file);
    }
    return file;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& msg) const {
    throw InputError(path_, line, msg);
  }

  void check_not_binary() const {
    const void* nul = std::memchr(p_, '\0', static_cast<std::size_t>(end_ - p_));
    if (nul != nullptr) {
      std::size_t line = 1;
      for (const char* q = p_; q != static_cast<const char*>(nul); ++q) {
        line += *q == '\n';
      }
      fail(line, "binary data (a NUL byte), expected BVH text");
    }
  }

  // Next whitespace-separated token; empty at the end of the text. Sets tok_line_.
  std::string_view next() {
    while (p_ != end_ && is_space(*p_)) {
      line_ += *p_ == '\n';
      ++p_;
    }
    tok_line_ = line_;
    const char* start = p_;
    while (p_ != end_ && !is_space(*p_)) {
      ++p_;
    }
    return {start, static_cast<std::size_t>(p_ - start)};
  }

  // The rest of the current line, trimmed; the cursor stays before its newline.
  std::string_view rest_of_line() {
    while (p_ != end_ && is_blank(*p_)) {
      ++p_;
    }
    const char* start = p_;
    while (p_ != end_ && *p_ != '\n') {
      ++p_;
    }
    const char* stop = p_;
    while (stop != start && is_blank(stop[-1])) {
      --stop;
    }
    return {start, static_cast<std::size_t>(stop - start)};
  }

  void expect(std::string_view want, const std::string& context) {
    const std::string_view tok = next();
    if (!ascii_iequals(tok, want)) {
      fail(tok.empty() ? line_ : tok_line_,
           "expected '" + std::string(want) + "' " + context + ", found " +
               (tok.empty() ? std::string("the end of the file") : quote_bytes(tok)));
    }
  }

  // The next token as `what`; with `coordinate`, at most kMaxCoordinate in magnitude.
  double number(const std::string& what, bool coordinate = false) {
    const std::string_view tok = next();
    if (tok.empty()) {
      fail(line_, "unexpected end of file, expected " + what);
    }
    const double v = to_double(tok, tok_line_, what);
    if (coordinate && !(std::abs(v) <= kMaxCoordinate)) {
      fail(tok_line_, "expected " + what + " of magnitude at most " + kMaxCoordinateText +
                          ", found " + quote_bytes(tok));
    }
    return v;
  }

  double to_double(std::string_view tok, std::size_t line, const std::string& what) const {
    const char* b = tok.data();
    const char* e = b + tok.size();
    if (b != e && *b == '+') {
      ++b;
    }
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range) {
      fail(line, "number out of range " + quote_bytes(tok) + ", expected " + what);
    }
    if (ec != std::errc() || ptr != e) {
      fail(line, "expected " + what + ", found " + quote_bytes(tok));
    }
    if (!std::isfinite(v)) {
      fail(line, "expected a finite number for " + what + ", found " + quote_bytes(tok));
    }
    return v;
  }

  struct Open {
    std::size_t joint;  // owning joint
    bool end_site;
    bool has_offset;
    bool has_channels;
    std::size_t line;
  };

  std::size_t open_joint(BvhFile& file, std::optional<std::size_t> parent, std::size_t line,
                         std::vector<Open>& stack) {
    std::string_view name = rest_of_line();
    bool brace_on_line = false;
    if (!name.empty() && name.back() == '{') {
      name.remove_suffix(1);
      while (!name.empty() && is_blank(name.back())) {
        name.remove_suffix(1);
      }
      brace_on_line = true;
    }
    if (name.empty()) {
      fail(line, "expected a joint name after ROOT or JOINT");
    }
    if (stack.size() >= kBvhMaxDepth) {
      fail(line, "hierarchy nested deeper than " + std::to_string(kBvhMaxDepth) + " levels");
    }
    BvhJoint j;
    j.name = std::string(name);
    j.parent = parent;
    j.line = line;
    file.joints.push_back(std::move(j));
    if (!brace_on_line) {
      expect("{", "after joint " + quote_bytes(name));
    }
    stack.push_back({file.joints.size() - 1, false, false, false, line});
    return file.joints.size() - 1;
  }

  void parse_hierarchy(BvhFile& file) {
    std::vector<Open> stack;
    for (;;) {
      std::string_view tok = next();
      if (ascii_iequals(tok, "MOTION")) {
        break;
      }
      if (tok.empty()) {
        fail(line_, file.joints.empty() ? "unexpected end of file, expected ROOT"
                                        : "unexpected end of file, expected MOTION");
      }
      if (ascii_iequals(tok, "ROOT")) {
        open_joint(file, std::nullopt, tok_line_, stack);
        parse_body(file, stack);
        continue;
      }
      if (tok == "}") {
        fail(tok_line_, "unbalanced braces: '}' without a matching '{'");
      }
      fail(tok_line_, "expected ROOT or MOTION, found " + quote_bytes(tok));
    }
    if (file.joints.empty()) {
      fail(tok_line_, "no ROOT before MOTION, expected at least one joint");
    }
  }

  void parse_body(BvhFile& file, std::vector<Open>& stack) {
    while (!stack.empty()) {
      Open& top = stack.back();
      BvhJoint& joint = file.joints[top.joint];
      const std::string_view tok = next();
      const std::size_t line = tok_line_;
      if (ascii_iequals(tok, "OFFSET")) {
        if (top.has_offset) {
          fail(line, "a second OFFSET in " + quote_bytes(joint.name));
        }
        Eigen::Vector3d o;
        for (int k = 0; k < 3; ++k) {
          o[k] = number("an OFFSET coordinate", true);
        }
        if (top.end_site) {
          joint.end_sites.push_back(o);
        } else {
          joint.offset = o;
        }
        top.has_offset = true;
      } else if (ascii_iequals(tok, "CHANNELS") && !top.end_site) {
        if (top.has_channels) {
          fail(line, "a second CHANNELS in " + quote_bytes(joint.name));
        }
        parse_channels(file, joint, line);
        top.has_channels = true;
      } else if (ascii_iequals(tok, "JOINT") && !top.end_site) {
        if (!top.has_offset) {
          fail(line, "expected OFFSET before JOINT in " + quote_bytes(joint.name));
        }
        const std::size_t parent = top.joint;
        open_joint(file, parent, line, stack);
      } else if (ascii_iequals(tok, "End") && !top.end_site) {
        expect("Site", "after 'End'");
        expect("{", "after 'End Site'");
        if (stack.size() >= kBvhMaxDepth) {
          fail(line, "hierarchy nested deeper than " + std::to_string(kBvhMaxDepth) + " levels");
        }
        stack.push_back({top.joint, true, false, false, line});
      } else if (tok == "}") {
        if (!top.has_offset) {
          fail(line, std::string("expected OFFSET in ") +
                         (top.end_site ? "the End Site of " : "joint ") + quote_bytes(joint.name));
        }
        stack.pop_back();
      } else if (tok.empty() || ascii_iequals(tok, "MOTION") || ascii_iequals(tok, "ROOT")) {
        fail(tok.empty() ? line_ : line,
             std::string(tok.empty() ? "unexpected end of file" : "unbalanced braces") +
                 ": expected '}' to close " + (top.end_site ? "the End Site of " : "joint ") +
                 quote_bytes(joint.name) + " opened at line " + std::to_string(top.line));
      } else {
        fail(line,
             std::string("expected ") +
                 (top.end_site ? "OFFSET or '}'" : "OFFSET, CHANNELS, JOINT, End Site or '}'") +
                 " in " + quote_bytes(joint.name) + ", found " + quote_bytes(tok));
      }
    }
  }

  void parse_channels(BvhFile& file, BvhJoint& joint, std::size_t line) {
    const std::string_view count_tok = next();
    std::size_t n = 0;
    const auto [ptr, ec] =
        std::from_chars(count_tok.data(), count_tok.data() + count_tok.size(), n);
    if (count_tok.empty() || ec != std::errc() || ptr != count_tok.data() + count_tok.size() ||
        n > 6) {
      fail(line,
           "expected a channel count from 0 to 6 after CHANNELS, found " +
               (count_tok.empty() ? std::string("the end of the file") : quote_bytes(count_tok)));
    }
    joint.first_channel = file.channel_count;
    for (std::size_t k = 0; k < n; ++k) {
      const std::string_view name = next();
      const std::size_t name_line = tok_line_;
      if (name.empty()) {
        fail(line_, "unexpected end of file, expected " + std::to_string(n) + " channel names");
      }
      if (name_line != line) {
        fail(line, "CHANNELS " + std::to_string(n) + " lists " + std::to_string(k) +
                       " channel names on its line, expected " + std::to_string(n));
      }
      BvhChannel c;
      if (ascii_iequals(name, "Xposition")) {
        c = BvhChannel::Xposition;
      } else if (ascii_iequals(name, "Yposition")) {
        c = BvhChannel::Yposition;
      } else if (ascii_iequals(name, "Zposition")) {
        c = BvhChannel::Zposition;
      } else if (ascii_iequals(name, "Xrotation")) {
        c = BvhChannel::Xrotation;
      } else if (ascii_iequals(name, "Yrotation")) {
        c = BvhChannel::Yrotation;
      } else if (ascii_iequals(name, "Zrotation")) {
        c = BvhChannel::Zrotation;
      } else {
        fail(line, "unknown channel name " + quote_bytes(name) +
                       ", expected Xposition, Yposition, Zposition, Xrotation, Yrotation or "
                       "Zrotation");
      }
      for (BvhChannel prev : joint.channels) {
        if (prev == c) {
          fail(line,
               "channel " + quote_bytes(name) + " listed twice for " + quote_bytes(joint.name));
        }
      }
      joint.channels.push_back(c);
    }
    // More names on the same line than announced.
    const char* q = p_;
    while (q != end_ && is_blank(*q)) {
      ++q;
    }
    if (q != end_ && *q != '\n') {
      fail(line,
           "CHANNELS " + std::to_string(n) + " lists more channel names than " + std::to_string(n));
    }
    file.channel_count += n;
  }

  void parse_motion_header(BvhFile& file) {
    std::string_view tok = next();
    if (!ascii_iequals(tok.substr(0, 7), "Frames:")) {
      fail(tok.empty() ? line_ : tok_line_,
           "expected 'Frames:' after MOTION, found " +
               (tok.empty() ? std::string("the end of the file") : quote_bytes(tok)));
    }
    const std::size_t frames_line = tok_line_;
    // Some exporters glue the number to the keyword: "Frames:120".
    tok = tok.size() > 7 ? tok.substr(7) : next();
    unsigned long long n = 0;
    const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), n);
    if (tok.empty() || ec != std::errc() || ptr != tok.data() + tok.size()) {
      fail(frames_line, "expected a non-negative whole number of frames after 'Frames:', found " +
                            (tok.empty() ? std::string("the end of the file") : quote_bytes(tok)));
    }
    if (n == 0) {
      fail(frames_line, "'Frames: 0', expected at least one frame");
    }
    file.frames = static_cast<std::size_t>(n);
    frames_line_ = frames_line;
    expect("Frame", "after the frame count");
    tok = next();
    if (!ascii_iequals(tok.substr(0, 5), "Time:")) {
      fail(tok.empty() ? line_ : tok_line_,
           "expected 'Time:' after 'Frame', found " +
               (tok.empty() ? std::string("the end of the file") : quote_bytes(tok)));
    }
    const std::size_t time_line = tok_line_;
    const double t = tok.size() > 5 ? to_double(tok.substr(5), time_line, "a frame time in seconds")
                                    : number("a frame time in seconds");
    // With the rate given, the file's is only reported: 0 (exporters' "unknown") or any other
    // number that is not negative.
    if (!(t >= kMinFrameTime && t <= kMaxFrameTime) && !(rate_given_ && t >= 0.0)) {
      std::ostringstream range;
      range << "expected a frame time from " << kMinFrameTime << " to " << kMaxFrameTime
            << " seconds, found " << t << (t == 0.0 ? " (--fps gives the rate)" : "");
      fail(time_line, range.str());
    }
    file.frame_time = t;
    // Nothing else on the Frame Time line.
    const std::string_view rest = rest_of_line();
    if (!rest.empty()) {
      fail(time_line, "unexpected " + quote_bytes(rest) + " after the frame time");
    }
    if (file.channel_count == 0) {
      fail(frames_line, "the hierarchy has no channels, expected motion data");
    }
  }

  // The motion data in slices of whole lines, several per thread (a thread that starts late
  // takes fewer), each parsed straight into its place in file.values, when it is large and
  // regular: one frame per line, no blank lines between. Returns false for anything else, and
  // parse_values then reads it serially and reports the first error precisely.
  bool parse_values_in_parallel(BvhFile& file) {
    // A thread to start for every 1 MiB, a worker already started (`stillpoint detect`) woken
    // for every 128 KiB: with its posing, the 500-frame walk's 0.36 MB then take 0.2 to 0.4 ms
    // less (interleaved runs, docs/benchmarks.md).
    constexpr std::size_t kMinBytes = std::size_t{1} << 20;
    constexpr std::size_t kMinBytesWoken = std::size_t{1} << 17;
    constexpr std::size_t kSlicesPerThread = 4;
    const char* first = p_;
    const char* last = end_;
    while (first != last && is_space(*first)) {
      ++first;
    }
    while (last != first && is_space(last[-1])) {
      --last;
    }
    const std::size_t bytes = static_cast<std::size_t>(last - first);
    const std::size_t threads = thread_count(threads_, bytes, kMinBytes, kMinBytesWoken);
    const std::size_t c = file.channel_count;
    if (threads < 2 || file.frames > frames_that_fit(bytes, c)) {
      return false;  // too small for threads, or cannot hold 'Frames:' (parse_values says so)
    }
    const std::size_t slices = kSlicesPerThread * threads;
    std::vector<const char*> cuts{first};
    for (std::size_t k = 1; k < slices; ++k) {
      const char* m = std::max(first + bytes / slices * k, cuts.back());
      const void* nl = std::memchr(m, '\n', static_cast<std::size_t>(last - m));
      cuts.push_back(nl ? static_cast<const char*>(nl) + 1 : last);
    }
    cuts.push_back(last);
    // Frames before each slice, one per line; the last line has no newline.
    std::vector<std::size_t> before{0};
    for (std::size_t k = 0; k < slices; ++k) {
      const std::size_t lines =
          newlines(cuts[k], cuts[k + 1]) + (cuts[k] != last && cuts[k + 1] == last ? 1 : 0);
      before.push_back(before.back() + lines);
    }
    if (before.back() != file.frames) {
      return false;
    }
    file.values.resize(file.frames * c);  // not written here: each slice fills its own
    const std::vector<double> limit = channel_limits(file);
    std::vector<char> ok(slices, 0);
    parallel_for(slices, threads, [&](std::size_t k) {
      struct Cursor {
        double* p;
        void push_back(double v) { *p++ = v; }
      };
      double* const begin = file.values.data() + before[k] * c;
      Cursor out{begin};
      const std::size_t frames = before[k + 1] - before[k];
      std::size_t line = 0, last_line = 0;  // not needed: errors are parse_values' to report
      ok[k] = scan_values(cuts[k], cuts[k + 1], c, limit.data(), frames, out, line, last_line,
                          [](Defect, std::size_t, std::string_view, std::errc) { return false; }) &&
              out.p == begin + frames * c;  // a blank line leaves the slice short
    });
    if (std::find(ok.begin(), ok.end(), 0) != ok.end()) {
      file.values.clear();
      return false;
    }
    p_ = end_;
    return true;
  }

  // The newlines in [p, end), found by memchr one after the other: on lines of motion data
  // (hundreds of bytes each) ten times faster than std::count, which counted 2 MB in 0.55 ms
  // of the serial part of a parallel read.
  static std::size_t newlines(const char* p, const char* end) {
    std::size_t n = 0;
    while (const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p))) {
      ++n;
      p = static_cast<const char*>(nl) + 1;
    }
    return n;
  }

  // The most frames of c values `bytes` of text can hold: every value takes at least two
  // bytes (a digit and a separator, but for the last).
  static std::size_t frames_that_fit(std::size_t bytes, std::size_t c) {
    return bytes / (2 * c) + 1;
  }

  // What can be wrong with a line of motion data.
  enum class Defect { extra_frame, few_values, bad_number, too_far, more_values };

  // The text of the number that starts at p.
  static std::string_view token_at(const char* p, const char* end) {
    const char* e = p;
    while (e != end && !is_space(*e)) {
      ++e;
    }
    return {p, static_cast<std::size_t>(e - p)};
  }

  // The largest magnitude of each channel's values: kMaxCoordinate for positions, the
  // largest double for angles (any finite angle is a rotation).
  static std::vector<double> channel_limits(const BvhFile& file) {
    std::vector<double> limit(file.channel_count, std::numeric_limits<double>::max());
    for (const BvhJoint& j : file.joints) {
      for (std::size_t k = 0; k < j.channels.size(); ++k) {
        if (is_position(j.channels[k])) {
          limit[j.first_channel + k] = kMaxCoordinate;
        }
      }
    }
    return limit;
  }

  // The frames of [p, end), c values per non-blank line, appended to `out`, at most max_frames
  // of them, value k of a line at most limit[k] in magnitude; `line` counts the lines passed
  // and `last_line` is the line of the last frame. On a defect returns fail(defect, k, token,
  // ec): k the values read on the line, token the text of a bad number and ec its from_chars
  // error. parse_values throws there, a slice gives up (and parse_values then reports the
  // defect).
  template <class Out, class Fail>
  static bool scan_values(const char* p, const char* end, std::size_t c, const double* limit,
                          std::size_t max_frames, Out& out, std::size_t& line,
                          std::size_t& last_line, const Fail& fail) {
    std::size_t frames = 0;
    for (;;) {
      while (p != end && is_blank(*p)) {
        ++p;
      }
      if (p == end) {
        return true;
      }
      if (*p == '\n') {
        ++line;
        ++p;
        continue;
      }
      if (frames == max_frames) {
        return fail(Defect::extra_frame, 0, std::string_view(), std::errc());
      }
      for (std::size_t k = 0; k < c; ++k) {
        while (p != end && is_blank(*p)) {
          ++p;
        }
        if (p == end || *p == '\n') {
          return fail(Defect::few_values, k, std::string_view(), std::errc());
        }
        const char* b = *p == '+' ? p + 1 : p;
        double v;
        const char* q = read_plain_decimal(b, end, v);
        if (!q) {
          const auto [ptr, ec] = std::from_chars(b, end, v);
          if (ec != std::errc() || (ptr != end && !is_space(*ptr)) || !std::isfinite(v)) {
            return fail(Defect::bad_number, k, token_at(p, end), ec);
          }
          q = ptr;
        }
        if (!(std::abs(v) <= limit[k])) {
          return fail(Defect::too_far, k, token_at(p, end), std::errc());
        }
        out.push_back(v);
        p = q;
      }
      while (p != end && is_blank(*p)) {
        ++p;
      }
      if (p != end && *p != '\n') {
        return fail(Defect::more_values, c, std::string_view(), std::errc());
      }
      ++frames;
      last_line = line;
    }
  }

  void parse_values(BvhFile& file) {
    const std::size_t c = file.channel_count;
    // The text bounds the allocation whatever 'Frames:' claims.
    const std::size_t fit = frames_that_fit(static_cast<std::size_t>(end_ - p_), c);
    file.values.reserve(std::min(file.frames, fit) * c);
    std::size_t last_line = line_;  // line of the last frame read
    const std::string count = std::to_string(c);
    const std::vector<double> limit = channel_limits(file);
    scan_values(
        p_, end_, c, limit.data(), file.frames, file.values, line_, last_line,
        [&](Defect d, std::size_t k, std::string_view tok, std::errc ec) -> bool {
          switch (d) {
            case Defect::extra_frame:
              fail(line_, "more lines of motion data than 'Frames: " + std::to_string(file.frames) +
                              "' (line " + std::to_string(frames_line_) + ")");
            case Defect::few_values:
              fail(line_,
                   "expected " + count + " values on this frame, found " + std::to_string(k));
            case Defect::bad_number: {
              const std::string where = " for channel " + std::to_string(k + 1) + " of " + count;
              if (ec == std::errc::result_out_of_range) {
                fail(line_, "number out of range " + quote_bytes(tok) + where);
              }
              fail(line_, "expected a finite number" + where + ", found " + quote_bytes(tok));
            }
            case Defect::too_far:
              fail(line_, "expected a position of magnitude at most " +
                              std::string(kMaxCoordinateText) + " for channel " +
                              std::to_string(k + 1) + " of " + count + ", found " +
                              quote_bytes(tok));
            case Defect::more_values:
              fail(line_, "expected " + count + " values on this frame, found more");
          }
          return false;
        });
    const std::size_t frames_read = file.values.size() / c;
    if (frames_read < file.frames) {
      fail(last_line, "truncated: 'Frames: " + std::to_string(file.frames) + "' (line " +
                          std::to_string(frames_line_) + ") but the data ends after " +
                          std::to_string(frames_read) + " frames");
    }
    p_ = end_;
  }

  const char* p_;
  const char* end_;
  const std::string& path_;
  std::size_t threads_;
  bool rate_given_;
  std::size_t line_ = 1;
  std::size_t tok_line_ = 1;
  std::size_t frames_line_ = 0;
};

// Classic Mac OS line ends (CR alone, as some old exporters write) read as LF: the parser
// counts lines by LF, and a CR is blank space to it. `storage` holds the converted text.
std::string_view with_lf_line_ends(std::string_view text, std::string& storage) {
  if (text.find('\n') != std::string_view::npos || text.find('\r') == std::string_view::npos) {
    return text;
  }
  storage.assign(text);
  std::replace(storage.begin(), storage.end(), '\r', '\n');
  return storage;
}

}  // namespace

BvhFile parse_bvh(std::string_view text, const std::string& path, std::size_t threads,
                  bool rate_given) {
  std::string storage;
  return Parser(with_lf_line_ends(text, storage), path, threads, rate_given).parse();
}

BvhFile read_bvh(const std::string& path, std::size_t threads, bool rate_given) {
  return parse_bvh(file_bytes(path, "a BVH file"), path, threads, rate_given);
}

BvhFile read_bvh_header(const std::string& path, bool rate_given) {
  // The shared takes' hierarchies are 0.2 to 35 KB (100 joints); a batch reads every file's
  // header.
  constexpr std::size_t kPrefix = std::size_t{64} << 10;
  std::string text = file_bytes(path, "a BVH file", kPrefix);
  if (text.size() == kPrefix) {
    // Up to the end of the 'Frame Time:' line, else the whole file.
    const std::size_t motion = text.find("MOTION");
    const std::size_t time = motion == std::string::npos ? motion : text.find("Time:", motion);
    const std::size_t eol = time == std::string::npos ? time : text.find('\n', time);
    if (eol == std::string::npos) {
      text = file_bytes(path, "a BVH file");
    } else {
      text.resize(eol + 1);
    }
  }
  std::string storage;
  return Parser(with_lf_line_ends(text, storage), path, 1, rate_given).parse(false);
}

}  // namespace stillpoint
