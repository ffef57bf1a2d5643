// Random valid scenes (a fixed seed, both plants, at most 2 s each): none crashes, no
// output holds NaN or inf unless the metrics report a numerical failure, and the command
// line's exit code says the same (0, or 1 for a numerical failure).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "engine/simulation.h"
#include "outputs/metrics_json.h"
#include "outputs/trajectory_csv.h"
#include "scene/scene_loader.h"
#include "tests/test_files.h"

namespace {

namespace fs = std::filesystem;

// Draws from the raw 64-bit engine (its sequence is fixed by the standard), so the scenes
// are the same on every platform.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  int Integer(int lo, int hi) { return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1)); }
  template <class T, size_t N>
  const T& Choice(const T (&options)[N]) {
    return options[engine_() % N];
  }

 private:
  std::mt19937_64 engine_;
};

std::string Num(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6g", v);
  return s;
}

std::string Pair(Draw& d, double lo, double hi) { return "[" + Num(d.Uniform(lo, hi)) + ", " + Num(d.Uniform(lo, hi)) + "]"; }

std::string Motion(Draw& d) {
  const char* kinds[] = {"fixed", "constant_velocity", "constant_acceleration", "circular", "waypoints", "waypoints_timed"};
  const std::string kind = d.Choice(kinds);
  const std::string start = Pair(d, -6, 6);
  if (kind == "fixed") return "{type: fixed, start: " + start + "}";
  if (kind == "constant_velocity") return "{type: constant_velocity, start: " + start + ", velocity: " + Pair(d, -2, 2) + "}";
  if (kind == "constant_acceleration") {
    return "{type: constant_acceleration, start: " + start + ", velocity: " + Pair(d, -1, 1) +
           ", acceleration: " + Pair(d, -1, 1) + "}";
  }
  if (kind == "circular") {
    return "{type: circular, start: " + start + ", centre: " + Pair(d, -6, 6) + ", angular_rate: " + Num(d.Uniform(-2, 2)) + "}";
  }
  if (kind == "waypoints") {
    return "{type: waypoints, start: " + start + ", waypoints: [" + Pair(d, -6, 6) + ", " + Pair(d, -6, 6) +
           "], speed: " + Num(d.Uniform(0.1, 2)) + ", loop: " + (d.Integer(0, 1) ? "true" : "false") + "}";
  }
  return "{type: waypoints_timed, waypoints: [[0, " + Num(d.Uniform(-6, 6)) + ", " + Num(d.Uniform(-6, 6)) + "], [" +
         Num(d.Uniform(0.1, 2)) + ", " + Num(d.Uniform(-6, 6)) + ", " + Num(d.Uniform(-6, 6)) + "]]}";
}

std::string Shape(Draw& d) {
  switch (d.Integer(0, 2)) {
    case 0: return "{type: cylinder, radius: " + Num(d.Uniform(0.05, 1)) + ", height: " + Num(d.Uniform(0.2, 2)) + "}";
    case 1: return "{type: sphere, radius: " + Num(d.Uniform(0.05, 1)) + "}";
    default:
      return "{type: box, size: [" + Num(d.Uniform(0.1, 2)) + ", " + Num(d.Uniform(0.1, 2)) + ", " +
             Num(d.Uniform(0.1, 2)) + "], yaw: " + Num(d.Uniform(-3, 3)) + "}";
  }
}

std::string Controller(Draw& d) {
  if (d.Integer(0, 4) == 0) return "{type: lqr}";
  const char* costs[] = {"ppf", "mohammadi2016", "rostami2018", "none"};
  return std::string("{type: sdre, cost: ") + d.Choice(costs) + "}";
}

std::string RandomScene(Draw& d, int i, const char* plant) {
  std::string s = "name: random-" + std::to_string(i) + "\nplant: " + plant + "\nduration: " +
                  Num(0.01 * d.Integer(10, 200)) + "\nstop_on_collision: " + (d.Integer(0, 1) ? "true" : "false") +
                  "\nrobot: {saturate_inputs: " + (d.Integer(0, 1) ? "true" : "false") + "}\n" +
                  "start: {x: " + Num(d.Uniform(-5, 5)) + ", y: " + Num(d.Uniform(-5, 5)) + ", theta: " +
                  Num(d.Uniform(-3.1, 3.1)) + ", v: " + Num(d.Uniform(-1, 2)) + ", phi: " + Num(d.Uniform(-0.5, 0.5)) +
                  "}\ngoal: {x: " + Num(d.Uniform(-8, 8)) + ", y: " + Num(d.Uniform(-8, 8)) + "}\n" +
                  "controller: " + Controller(d) + "\nobstacles:\n";
  const int n = d.Integer(0, 5);
  for (int k = 0; k < n; ++k) {
    s += "  - shape: " + Shape(d) + "\n    motion: " + Motion(d) + "\n";
  }
  return s;
}

bool HasNonFinite(const std::string& text) {
  return text.find("nan") != std::string::npos || text.find("inf") != std::string::npos;
}

int RunCli(const fs::path& scene, const fs::path& out) {
  const std::string command = std::string(TESTBED_CLI) + " run -q --no-plots '" + scene.string() + "' --out '" +
                              out.string() + "' > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RandomScenes, NoCrashNoSilentNonFiniteAndTheDocumentedExitCodes) {
  const fs::path dir = testbed::testing_files::FreshDir("random", "scenes", true);
  Draw draw(20261217);
  int loaded = 0, failed_numerically = 0;
  for (int i = 0; i < 300; ++i) {
    const char* plant = i % 2 == 0 ? "kinematic" : "dynamic";
    const std::string text = RandomScene(draw, i, plant);
    testbed::scene::Scene scene;
    try {
      scene = testbed::scene::LoadSceneFromString(text, "random.yaml");
    } catch (const testbed::config::SceneError& e) {
      continue;  // a rule the generator does not know (e.g. a start inside the steering limit): fine
    }
    ++loaded;
    const testbed::engine::RunResult r = testbed::engine::RunScene(scene);
    const bool numerical = r.metrics.numerical_failure.has_value();
    failed_numerically += numerical;
    const std::string csv = testbed::outputs::TrajectoryCsv(scene, r);
    const std::string json = testbed::outputs::MetricsJson(scene, r.metrics).dump(2);
    if (!numerical) {
      EXPECT_FALSE(HasNonFinite(csv)) << "scene " << i << " wrote NaN/inf without a numerical failure:\n" << text;
      EXPECT_FALSE(HasNonFinite(json)) << "scene " << i << ":\n" << text;
    }
    if (i % 15 == 0) {  // the command line on a sample
      const fs::path file = dir / ("scene-" + std::to_string(i) + ".yaml");
      std::ofstream(file) << text;
      EXPECT_EQ(RunCli(file, dir / ("out-" + std::to_string(i))), numerical ? 1 : 0) << text;
    }
  }
  EXPECT_GE(loaded, 250) << "the generator should make valid scenes";
  RecordProperty("loaded", loaded);
  RecordProperty("numerical_failures", failed_numerically);
}

}  // namespace
