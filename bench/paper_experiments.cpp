// The paper's four experiments (Salvati et al. 2004, §4 and Table 1) plus a treadmill walk,
// on the real takes: what stillpoint finds against what is known to be there, and how long
// detection takes. Usage: stillpoint_experiments MOCAP_DIR OUT_DIR
// (MOCAP_DIR is ../shared/data/mocap; OUT_DIR receives one HTML report per experiment).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "cli/detection_counts.hpp"
#include "io/detection_writer.hpp"
#include "io/html_report_writer.hpp"
#include "io/report_summary.hpp"
#include "io/take_loader.hpp"
#include "merge/detect_constraints.hpp"

using namespace stillpoint;

namespace {

Take slice(const Take& t, std::size_t first, std::size_t count) {
  Take s = t;
  s.frames = count;
  for (Object& o : s.objects) {
    o.world.assign(
        t.objects[&o - s.objects.data()].world.begin() + static_cast<std::ptrdiff_t>(first),
        t.objects[&o - s.objects.data()].world.begin() +
            static_cast<std::ptrdiff_t>(first + count));
  }
  return s;
}

std::size_t index_of(const Take& t, const std::string& name) {
  const auto i = find_object(t, name);
  if (!i) {
    std::fprintf(stderr, "no object %s\n", name.c_str());
    std::exit(1);
  }
  return *i;
}

// Minimum wall time of `runs` detections, milliseconds: on a shared VM the minimum is the
// stable figure (docs/benchmarks.md).
double time_ms(const Take& take, const DetectionSettings& s, Detection& out, int runs = 15) {
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    out = detect_constraints(take, s);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return *std::min_element(ms.begin(), ms.end());
}

// Runs of frames where joint `j` moves slower than 0.1 m/s for at least 0.1 s.
std::size_t stances(const Take& t, std::size_t j) {
  std::size_t n = 0, run = 0;
  for (std::size_t f = 0; f + 1 < t.frames; ++f) {
    const double v =
        (t.objects[j].world[f + 1].translation - t.objects[j].world[f].translation).norm() *
        t.metres_per_unit * t.fps;
    run = v < 0.1 ? run + 1 : 0;
    n += run == static_cast<std::size_t>(std::ceil(0.1 * t.fps));
  }
  return n;
}

void report(const std::string& out_dir, const std::string& name, const Take& take,
            const DetectionSettings& s, const Detection& d) {
  std::ofstream html(out_dir + "/" + name + ".html");
  write_html_report(html, take, s, d.constraints, detection_counts(d, take));
}

std::string feet(const Take& take, const Detection& d) {
  std::string out;
  for (const FootSummary& f : summarize(take, d.constraints).feet) {
    out += (out.empty() ? "" : ", ") + f.foot + " " + std::to_string(f.footprints());
  }
  return out;
}

struct Row {
  std::string name;
  std::size_t frames;
  double paper_s;
  double ms;
  std::string found;
  std::string known;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s MOCAP_DIR OUT_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1], out = argv[2];
  std::vector<Row> rows;
  const DetectionSettings defaults;

  // 1. Walking, 500 frames: footprints.
  const Take cmu = load_take({dir + "/cmu3dsmax_131_01_start_walk_stop.bvh"});
  const Take walk = slice(cmu, 250, 500);
  {
    Detection d;
    const double ms = time_ms(walk, defaults, d);
    report(out, "walking", walk, defaults, d);
    const std::size_t la = index_of(walk, "LeftAnkle"), ra = index_of(walk, "RightAnkle");
    rows.push_back(
        {"walking (CMU 131_01, frames 250-749)", 500, 4.69, ms, "footprints " + feet(walk, d),
         "stances (ankle < 0.1 m/s for 0.1 s): LeftAnkle " + std::to_string(stances(walk, la)) +
             ", RightAnkle " + std::to_string(stances(walk, ra))});
  }

  // 2. Dancing with a ball: a ball added to a real dance, generated from the right hand:
  //    held, thrown at 0.5 s, caught at 1.1 s, held, dropped at 1.5 s, at rest from 1.8 s.
  const Take dance_full = load_take({dir + "/cmuiclone_005_02_dance_pirouette.bvh"});
  {
    Take t = slice(dance_full, 0, 125);
    const std::size_t hand = index_of(t, "CC_Base_R_Hand");
    const double fps = t.fps, k = 1.0 / t.metres_per_unit;  // metres to file units
    const std::size_t fa = 30, fb = 66, fc = 90, fd = 108;
    const Eigen::Vector3d grip(0.0, -0.08 * k, 0.0);  // ball centre in hand coordinates
    Object ball;
    ball.name = "Ball";
    ball.prop = true;
    ball.world.resize(t.frames);
    const auto held = [&](std::size_t f) {
      RigidTransform b = t.objects[hand].world[f];
      b.translation = b.apply(grip);
      return b;
    };
    const RigidTransform release = held(fa), caught = held(fb), drop = held(fc);
    const Eigen::Vector3d g(0, -9.81 * k, 0);
    const double T = static_cast<double>(fb - fa) / fps;
    const Eigen::Vector3d v0 = (caught.translation - release.translation - 0.5 * g * T * T) / T;
    Eigen::Vector3d rest = drop.translation;
    rest.y() = 0.11 * k;
    for (std::size_t f = 0; f < t.frames; ++f) {
      if (f <= fa || (f >= fb && f <= fc)) {
        ball.world[f] = held(f);
      } else if (f < fb) {
        const double dt = static_cast<double>(f - fa) / fps;
        ball.world[f].rotation = release.rotation;
        ball.world[f].translation = release.translation + v0 * dt + 0.5 * g * dt * dt;
      } else if (f < fd) {
        const double x = static_cast<double>(f - fc) / static_cast<double>(fd - fc);
        ball.world[f].rotation = drop.rotation;
        ball.world[f].translation = drop.translation + (rest - drop.translation) * (x * x);
      } else {
        ball.world[f].rotation = drop.rotation;
        ball.world[f].translation = rest;
      }
    }
    t.objects.push_back(ball);
    t.files.push_back("(generated ball)");
    DetectionSettings s;
    s.references = {"world", "Ball"};
    s.objects = {"CC_Base_R_Hand", "Ball"};
    Detection d;
    const double ms = time_ms(t, s, d);
    report(out, "dancing_with_a_ball", t, s, d);
    std::string found;
    for (const Constraint& c : d.constraints) {
      if (c.kind == ConstraintKind::rigid) {
        found += (found.empty() ? "" : "; ") + t.objects[c.object].name + "/" +
                 (c.reference ? t.objects[*c.reference].name : "world") + " rigid " +
                 std::to_string(c.start) + "-" + std::to_string(c.end);
      }
    }
    rows.push_back({"dancing with a ball (CMU 05_02 + generated ball)", 125, 0.2, ms, found,
                    "hand/ball rigid 0-30 and 66-90; ball/world rigid 108-124"});
  }

  // 3. A waiting man, 100 frames: both feet planted throughout.
  {
    const Take idle = slice(load_take({dir + "/games105_idle.bvh"}), 0, 100);
    Detection d;
    const double ms = time_ms(idle, defaults, d);
    report(out, "waiting_man", idle, defaults, d);
    std::string cover;
    for (const FootSummary& f : summarize(idle, d.constraints).feet) {
      cover +=
          (cover.empty() ? "" : ", ") + f.foot + " " + std::to_string(f.frames()) + "/100 frames";
    }
    rows.push_back({"waiting man (GAMES-105 idle, frames 0-99)", 100, 0.12, ms,
                    "feet covered: " + cover, "both feet planted on all 100 frames"});
  }

  // 4. A dance, 125 frames.
  {
    const Take dance = slice(dance_full, 125, 125);
    Detection d;
    const double ms = time_ms(dance, defaults, d);
    report(out, "dance", dance, defaults, d);
    rows.push_back(
        {"dance (CMU 05_02, frames 125-249)", 125, 0.45, ms, "footprints " + feet(dance, d),
         "stances: L " + std::to_string(stances(dance, index_of(dance, "CC_Base_L_Foot"))) +
             ", R " + std::to_string(stances(dance, index_of(dance, "CC_Base_R_Foot")))});
  }

  // 5. Treadmill: the walk re-expressed on a belt that moves back at the walking speed.
  {
    Take t = walk;
    const std::size_t hips = index_of(t, "Hips");
    Eigen::Vector3d v =
        (t.objects[hips].world.back().translation - t.objects[hips].world.front().translation) /
        static_cast<double>(t.frames - 1);
    v.y() = 0.0;  // per frame, horizontal
    for (Object& o : t.objects) {
      for (std::size_t f = 0; f < t.frames; ++f) {
        o.world[f].translation -= v * static_cast<double>(f);
      }
    }
    Object belt;
    belt.name = "Belt";
    belt.prop = true;
    belt.zone = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1.0 / t.metres_per_unit)};
    belt.world.resize(t.frames);
    for (std::size_t f = 0; f < t.frames; ++f) {
      belt.world[f].translation = -v * static_cast<double>(f);
    }
    t.objects.push_back(belt);
    t.files.push_back("(generated belt)");
    Detection d;
    const double ms = time_ms(t, defaults, d);
    report(out, "treadmill", t, defaults, d);
    std::size_t on_belt = 0, on_world = 0;
    for (const Constraint& c : d.constraints) {
      const std::string n = t.objects[c.object].name;
      if (n.find("Ankle") == std::string::npos && n.find("Toe") == std::string::npos) {
        continue;
      }
      (c.reference ? on_belt : on_world)++;
    }
    rows.push_back({"treadmill (the walk on a belt)", 500, 0.0, ms,
                    "foot constraints: " + std::to_string(on_belt) + " against the belt, " +
                        std::to_string(on_world) + " against the world",
                    "footprints against the belt, none against the world"});
  }

  std::printf("| experiment | frames | paper (s) | stillpoint (ms) | found | known |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %zu | %s | %.2f | %s | %s |\n", r.name.c_str(), r.frames,
                r.paper_s > 0 ? std::to_string(r.paper_s).substr(0, 4).c_str() : "–", r.ms,
                r.found.c_str(), r.known.c_str());
  }
  return 0;
}
