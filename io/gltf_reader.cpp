// read_gltf: runs the stillpoint-gltf helper and decodes what it writes (gltf_reader.hpp).

#include "io/gltf_reader.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "io/gltf_stream.hpp"
#include "io/input_error.hpp"
#include "kernel/ascii.hpp"

extern char** environ;

namespace stillpoint {
namespace {

constexpr const char* kHelper = "stillpoint-gltf";

// The reader's time limit, seconds: Assimp reads a large take in a few seconds, and a file
// on which it loops or blocks must not hang stillpoint. STILLPOINT_GLTF_TIMEOUT overrides it.
constexpr double kDefaultTimeLimit = 120.0;

double time_limit() {
  const char* env = std::getenv("STILLPOINT_GLTF_TIMEOUT");
  if (env != nullptr) {
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end != env && *end == '\0' && v > 0.0 && v <= 86400.0) {
      return v;
    }
  }
  return kDefaultTimeLimit;
}

std::string executable_dir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) {
    return {};
  }
  std::string p(buf, static_cast<std::size_t>(n));
  return p.substr(0, p.rfind('/'));
}

// STILLPOINT_GLTF_HELPER when set (packaging and tests), else next to the executable (the
// build's cli/ and an install's bin/), ../libexec, then where the build put it.
std::string helper_path() {
  if (const char* env = std::getenv("STILLPOINT_GLTF_HELPER"); env != nullptr && *env != '\0') {
    return access(env, X_OK) == 0 ? std::string(env) : std::string();
  }
  const std::string here = executable_dir();
  for (const std::string& c : {here + "/" + kHelper, here + "/../libexec/" + kHelper,
                               std::string(STILLPOINT_GLTF_HELPER_DIR) + "/" + kHelper}) {
    if (access(c.c_str(), X_OK) == 0) {
      return c;
    }
  }
  return {};
}

// Closes a descriptor when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) {
      close(fd);
    }
  }
};

// Reads `fd` to its end into `out`; false when `seconds` pass first. A read error ends the
// reading like the end of the stream: the decoder then finds the stream incomplete.
bool read_all_within(int fd, double seconds, std::string& out) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  char buf[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      return false;
    }
    pollfd pfd{fd, POLLIN, 0};
    const int ready = poll(&pfd, 1, static_cast<int>(std::min<long long>(left.count(), INT_MAX)));
    if (ready == 0 || (ready < 0 && errno == EINTR)) {
      continue;
    }
    const ssize_t n = ready < 0 ? -1 : read(fd, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return true;
    }
  }
}

}  // namespace

std::string assimp_format_of(const std::string& path) {
  return lower_extension(path) == ".fbx" ? "FBX" : "glTF";
}

GltfTake read_gltf(const std::string& path, std::size_t file_index, const std::string& clip) {
  const std::string format = assimp_format_of(path);
  const std::string helper = helper_path();
  if (helper.empty()) {
    throw InputError(path, 0,
                     "cannot read " + format + ": the " + std::string(kHelper) +
                         " helper is not installed next to stillpoint");
  }
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    throw InputError(path, 0, "cannot read " + format + ": " + std::strerror(errno));
  }
  Fd read_end{fds[0]}, write_end{fds[1]};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, write_end.fd, STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv{const_cast<char*>(helper.c_str()), const_cast<char*>(path.c_str())};
  if (!clip.empty()) {
    argv.push_back(const_cast<char*>(clip.c_str()));
  }
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, helper.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    throw InputError(
        path, 0,
        "cannot read " + format + ": cannot run " + helper + ": " + std::strerror(spawned));
  }
  close(write_end.fd);
  write_end.fd = -1;
  std::string bytes;
  const double limit = time_limit();
  const bool finished = read_all_within(read_end.fd, limit, bytes);
  if (!finished) {
    kill(pid, SIGKILL);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", limit);
    throw InputError(path, 0,
                     "cannot read " + format + ": the reader took longer than " +
                         std::string(seconds) +
                         " s on this file (STILLPOINT_GLTF_TIMEOUT sets the limit)");
  }
  if (WIFSIGNALED(status)) {
    throw InputError(path, 0,
                     "cannot read " + format + ": the reader crashed on this file (signal " +
                         std::to_string(WTERMSIG(status)) + ")");
  }
  GltfTake take = read_gltf_stream(bytes, path);
  for (Object& o : take.objects) {
    o.file = file_index;
  }
  for (Clip& c : take.clips) {
    c.file = file_index;
  }
  return take;
}

}  // namespace stillpoint
