// `testbed`: the command-line front end. `run` simulates one scene and writes its
// outputs (metrics, trajectory, plots, and with --render frames and video); `check` runs
// scenes against their `expect:` blocks; `compare` runs one scene on both plants and
// writes both runs (rendered too with --render) and their comparison; `export` prints the
// effective scene; `sweep` runs studies over many runs (app/sweep_command.h). The scene
// commands take --set KEY=VALUE / --unset KEY overrides. Exit codes: 0 success, 1 a run
// failed or an expectation did not hold, 2 bad input, 3 a bug.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/exit_code.h"
#include "app/install_layout.h"
#include "app/progress_bar.h"
#include "app/render_loader.h"
#include "app/sweep_command.h"
#include "config/overrides.h"
#include "config/schema_docs.h"
#include "engine/simulation.h"
#include "math/quantile.h"
#include "outputs/expectations.h"
#include "outputs/output_directory.h"
#include "outputs/output_stage.h"
#include "outputs/run_directory_reader.h"
#include "outputs/run_plots.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"
#include "scene/scene_schema.h"

namespace {

using testbed::config::Override;
using testbed::engine::RunMetrics;
using testbed::scene::Scene;
using Overrides = std::vector<Override>;

using testbed::app::kExitBadInput;
using testbed::app::kExitFailed;
using testbed::app::ProgressBar;
using testbed::outputs::OutputDirectory;

std::string Seconds(const std::optional<double>& t) {
  if (!t) return "never";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", *t);
  return buf;
}

void PrintSummary(const Scene& scene, const RunMetrics& m, double wall_s) {
  std::printf("scene %s (%s plant, %s", scene.name.c_str(),
              std::string(ToString(scene.plant)).c_str(),
              std::string(testbed::controllers::LawName(scene.controller.law)).c_str());
  if (const auto cost = testbed::controllers::CostNameOf(scene.controller)) {
    std::printf(" cost %s", std::string(*cost).c_str());
  }
  std::printf(")\n");
  if (m.collisions.empty()) {
    std::printf("  collision       no\n");
  } else {
    const testbed::engine::CollisionEvent& first = m.collisions.front();
    std::printf("  collision       YES: '%s' at t=%.3f s (%s at (%.3f, %.3f) m", first.name.c_str(), first.time,
                first.contact.robot_part < 0 ? "chassis" : "wheel", first.contact.point.x(),
                first.contact.point.y());
    if (first.contact.impulse) std::printf(", impulse %.3g N*s", *first.contact.impulse);
    std::printf(")\n");
  }
  if (std::isfinite(m.min_clearance)) {
    std::printf("  min clearance   %.4f m at t=%.3f s\n", m.min_clearance, m.min_clearance_time);
  } else {
    std::printf("  min clearance   none (no obstacles; null in metrics.json)\n");
  }
  std::printf("  reach time      %s   settle time %s\n", Seconds(m.reach_time).c_str(),
              Seconds(m.settle_time).c_str());
  std::printf("  path length     %.4f m   final error %.4f m\n", m.path_length, m.final_error);
  std::printf("  max |a|, |w|    %.4f m/s^2, %.4f rad/s   admissible %s\n", m.max_abs_a,
              m.max_abs_omega, m.admissible ? "yes" : "no");
  std::printf("  riccati         %ld failures of %ld control steps\n", m.riccati_failures,
              m.control_steps);
  if (m.max_tilt > 0.1) {
    std::printf("  max tilt        %.3f rad at t=%.3f s%s\n", m.max_tilt, m.max_tilt_time,
                m.max_tilt > 1.5707963 ? " (ROLLED OVER)" : "");
  }
  if (m.numerical_failure) std::printf("  NUMERICAL FAILURE: %s\n", m.numerical_failure->c_str());
  std::printf("  wall time       %.1f ms (%.0fx real time)\n", wall_s * 1e3,
              wall_s > 0 ? m.simulated_time / wall_s : 0.0);
}

// The safety filter's line: what it did (as in metrics.json) and its time per step,
// which is printed only (it differs between runs).
void PrintFilterSummary(const testbed::engine::RunResult& run) {
  if (!run.metrics.filter) return;
  const testbed::engine::FilterMetrics& f = *run.metrics.filter;
  std::printf("  safety filter   barrier active %ld, input bound %ld, limit %ld steps; slack %ld steps (max %.3g m/s^2)\n",
              f.barrier_active_steps, f.input_bound_active_steps, f.limit_active_steps, f.slack_steps, f.max_slack);
  if (std::isfinite(f.min_barrier)) {
    std::printf("                  min barrier %.4f m at t=%.3f s\n", f.min_barrier, f.min_barrier_time);
  }
  if (f.failures > 0) std::printf("  FILTER: %ld steps with an unsolved QP (u = u_nom clamped)\n", f.failures);
  std::vector<double> us;
  for (const testbed::engine::ControlSample& s : run.trajectory) us.push_back(s.filter.seconds * 1e6);
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  std::printf("  filter time     median %.1f us, p99 %.1f us, max %.1f us per step\n",
              testbed::math::Quantile(us, 0.5), testbed::math::Quantile(us, 0.99), us.back());
}

// The sensing model's lines (as in metrics.json), with a sensing block.
void PrintSensingSummary(const testbed::engine::RunMetrics& m) {
  if (!m.sensing) return;
  const testbed::engine::SensingMetrics& s = *m.sensing;
  std::printf("  sensing         %ld obstacle measurements: %ld dropped, %ld out of range, %ld out of view\n",
              s.measurements, s.dropped, s.out_of_range, s.out_of_view);
  if (s.shown_pairs > 0) {
    std::printf("                  shown error: obstacle centre rms %.3g m (max %.3g), velocity rms %.3g m/s\n",
                s.position_error_rms, s.position_error_max, s.velocity_error_rms);
  } else {
    std::printf("                  no obstacle was ever shown to the controller\n");
  }
  std::printf("                  shown error: state x, y rms %.3g, %.3g m, theta %.3g rad\n", s.state_error_rms[0],
              s.state_error_rms[1], s.state_error_rms[2]);
}

struct Timed {
  testbed::engine::RunResult result;
  double wall_s;
};

// Runs the scene with a progress bar of its simulated time (`what` labels it).
Timed RunTimed(const Scene& scene, ProgressBar::Mode progress, const std::string& what,
               testbed::engine::RunObserver* observer = nullptr) {
  testbed::app::RunProgress shown(observer, what, scene.duration, progress);
  const auto t0 = std::chrono::steady_clock::now();
  testbed::engine::RunResult result = testbed::engine::RunScene(scene, &shown);
  const auto t1 = std::chrono::steady_clock::now();
  shown.Finish();
  return {std::move(result), std::chrono::duration<double>(t1 - t0).count()};
}

// The line about the plots, when they were drawn into `plots`.
std::string PlotsLine(const Scene& scene, const testbed::outputs::OutputReport& report,
                      const std::filesystem::path& plots) {
  if (!report.plots) return "";
  std::string names, formats;
  for (const std::string& name : testbed::outputs::PlotNames()) names += (names.empty() ? "" : ",") + name;
  for (const testbed::scene::PlotFormat f : scene.output.plots.formats) {
    formats += (formats.empty() ? "" : ",") + std::string(testbed::scene::kPlotFormatNames.Name(f));
  }
  return "  plots           " + plots.string() + "/{" + names + "}.{" + formats + "} (and .gp, .dat)\n";
}

// What a run writes into its directory: its files, and with `drawn` its plots, frames and video.
std::vector<std::string> RunNames(bool drawn) {
  std::vector<std::string> names = {testbed::outputs::kSceneFile, testbed::outputs::kTrajectoryFile,
                                    testbed::outputs::kMetricsFile};
  if (drawn) names.insert(names.end(), {testbed::outputs::kPlotsDir, testbed::render::kFramesDir, testbed::render::kVideoFile});
  return names;
}

// Puts a run's outputs in place; says so when something of the user's in the old directory
// could not be put back at its path (it is kept, and named).
void Commit(OutputDirectory& dir) {
  const std::string warning = dir.Commit();
  if (!warning.empty()) std::fprintf(stderr, "testbed: warning: %s\n", warning.c_str());
}

// Runs `write` (what writes into dir's staging); its errors name the final paths.
template <class Write>
auto Writing(const OutputDirectory& dir, Write&& write) {
  try {
    return write();
  } catch (const testbed::config::InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(dir.InFinalTerms(e.what()));
  }
}

// Renders a run's frames and video (as its scene's output.render says) into its directory
// (inside `dir`'s staging); returns the lines to print.
std::string Render(const testbed::outputs::RunArtefacts& run, const testbed::outputs::OutputDirectory& dir,
                   const testbed::render::RenderSession& session, const testbed::engine::RunObserver& recorder,
                   ProgressBar::Mode progress) {
  const Scene& scene = *run.scene;
  const std::filesystem::path& out = run.dir;
  std::optional<ProgressBar> bar;  // made at the first frame, when the total is known
  const testbed::render::RenderReport r = session.Render(
      scene, recorder, out,
      [progress, &scene, &bar](int done, int total) {
        if (!bar) bar.emplace("rendering", total, "frames", progress);
        bar->Update(done);
        if (done < total) return;
        bar->Finish(done);
        if (scene.output.render.video && progress != ProgressBar::Mode::kOff && isatty(fileno(stderr))) {
          std::fprintf(stderr, "  encoding: waiting for ffmpeg...\n");
        }
      });
  char line[512];
  std::string text;
  if (r.video) {
    std::snprintf(line, sizeof line, "  video           %s (%d frames at %g fps, %dx%d)\n",
                  dir.Shown(*r.video).string().c_str(), r.frames, scene.output.render.fps,
                  scene.output.render.width, scene.output.render.height);
    text += line;
  }
  if (!r.pngs.empty()) {
    std::snprintf(line, sizeof line, "  frames          %zu PNG in %s/frames/\n", r.pngs.size(),
                  dir.Shown(out).string().c_str());
    text += line;
  }
  std::snprintf(line, sizeof line, "  render wall     %.2f s rendering, %.2f s encoding\n",
                r.render_seconds, r.encode_seconds);
  text += line;
  if (!r.note.empty()) text += "  note            " + r.note + "\n";
  return text;
}

int RunCommand(const std::string& scene_path, const Overrides& overrides, const std::string& out_dir,
               bool quiet, ProgressBar::Mode progress, const std::string& assets) {
  const Scene scene = testbed::scene::LoadScene(scene_path, overrides);
  const std::filesystem::path out = out_dir.empty() ? std::filesystem::path("out") / scene.name
                                                    : std::filesystem::path(out_dir);
  std::unique_ptr<testbed::render::RenderSession> session;
  std::unique_ptr<testbed::engine::RunObserver> recorder;
  if (scene.output.render.enabled) {
    session = testbed::app::OpenRenderSession(scene, assets);  // a bad mesh: exit 2, nothing run
    recorder = session->MakeRecorder(scene);
  }
  OutputDirectory dir = OutputDirectory::Claim(out, RunNames(true));  // refused: exit 2, nothing run
  const Timed run = RunTimed(scene, progress, "simulating", recorder.get());
  testbed::outputs::OutputRequest request;
  request.runs.push_back({dir.staging(), &scene, &run.result, std::string(ToString(scene.plant))});
  request.plots_dir = dir.staging() / testbed::outputs::kPlotsDir;
  request.written = [&](const testbed::outputs::OutputReport&) {
    if (!quiet) {
      PrintSummary(scene, run.result.metrics, run.wall_s);
      PrintFilterSummary(run.result);
      PrintSensingSummary(run.result.metrics);
    }
  };
  if (recorder) {
    request.render = [&](const testbed::outputs::RunArtefacts& r) {
      return Render(r, dir, *session, *recorder, progress);
    };
  }
  const testbed::outputs::OutputReport report = Writing(dir, [&] { return testbed::outputs::WriteOutputs(request); });
  Commit(dir);
  if (!quiet) {
    std::printf("  outputs         %s/{metrics.json%s}\n%s%s", out.string().c_str(),
                scene.output.trajectory ? ",trajectory.csv" : "", PlotsLine(scene, report, out / testbed::outputs::kPlotsDir).c_str(),
                report.rendered.c_str());
  }
  return run.result.metrics.numerical_failure ? kExitFailed : 0;
}

std::string OrNever(const std::optional<double>& t) { return Seconds(t); }

void PrintComparison(const testbed::outputs::PlantComparison& c) {
  using testbed::outputs::PlantSummary;
  const PlantSummary& k = c.kinematic;
  const PlantSummary& d = c.dynamic;
  std::printf("                  %-14s %-14s\n", "kinematic", "dynamic");
  std::printf("  collision       %-14s %-14s\n", k.collision ? "YES" : "no", d.collision ? "YES" : "no");
  std::printf("  reach time      %-14s %-14s\n", OrNever(k.reach_time).c_str(), OrNever(d.reach_time).c_str());
  std::printf("  path length     %-14.4f %-14.4f m\n", k.path_length, d.path_length);
  std::printf("  final error     %-14.4f %-14.4f m\n", k.final_error, d.final_error);
  std::printf("  max |a|         %-14.4f %-14.4f m/s^2\n", k.max_abs_a, d.max_abs_a);
  std::printf("  max |w|         %-14.4f %-14.4f rad/s\n", k.max_abs_omega, d.max_abs_omega);
  std::printf("  deviation       position max %.4f m (t=%.2f s), rms %.4f m; heading max %.4f rad, rms %.4f rad\n",
              c.max_position_deviation, c.max_position_deviation_time, c.rms_position_deviation,
              c.max_heading_deviation, c.rms_heading_deviation);
}

// The scene as the overrides make it, then on `plant`: each plant's rules are checked at load.
Scene LoadOnPlant(const std::string& scene_path, Overrides overrides, testbed::scene::PlantType plant) {
  const std::string name(ToString(plant));
  overrides.push_back(testbed::config::Set("plant=" + name, "compare (" + name + " plant): --set plant=" + name));
  return testbed::scene::LoadScene(scene_path, overrides);
}

int CompareCommand(const std::string& scene_path, const Overrides& overrides, const std::string& out_dir,
                   bool quiet, ProgressBar::Mode progress, const std::string& assets) {
  const Scene scene = testbed::scene::LoadScene(scene_path, overrides);
  const std::filesystem::path out = out_dir.empty()
                                        ? std::filesystem::path("out") / (scene.name + "-compare")
                                        : std::filesystem::path(out_dir);
  const Scene kin = LoadOnPlant(scene_path, overrides, testbed::scene::PlantType::kKinematic);
  const Scene dyn = LoadOnPlant(scene_path, overrides, testbed::scene::PlantType::kDynamic);
  std::unique_ptr<testbed::render::RenderSession> session;  // one mesh set for both plants
  std::unique_ptr<testbed::engine::RunObserver> kin_rec, dyn_rec;
  if (scene.output.render.enabled) {
    session = testbed::app::OpenRenderSession(scene, assets);  // a bad mesh: exit 2, nothing run
    kin_rec = session->MakeRecorder(kin);
    dyn_rec = session->MakeRecorder(dyn);
  }
  OutputDirectory dir = OutputDirectory::Claim(out, {"kinematic", "dynamic", testbed::outputs::kComparisonFile,
                                                      testbed::outputs::kPlotsDir});  // refused: exit 2, nothing run
  const std::filesystem::path& staging = dir.staging();
  if (!quiet) std::printf("compare %s: running on the kinematic plant...\n", scene.name.c_str());
  const Timed k = RunTimed(kin, progress, "kinematic", kin_rec.get());
  if (!quiet) std::printf("compare %s: running on the dynamic plant...\n", scene.name.c_str());
  const Timed d = RunTimed(dyn, progress, "dynamic", dyn_rec.get());
  testbed::outputs::OutputRequest request;
  request.runs = {{staging / "kinematic", &kin, &k.result, "kinematic"},
                  {staging / "dynamic", &dyn, &d.result, "dynamic"}};
  request.comparison_file = staging / testbed::outputs::kComparisonFile;
  request.comparison_scene = &scene;
  request.plots_dir = staging / testbed::outputs::kPlotsDir;
  request.written = [&](const testbed::outputs::OutputReport& written) {
    if (quiet) return;
    std::printf("scene %s: kinematic %.1f ms, dynamic %.1f ms wall\n", scene.name.c_str(),
                k.wall_s * 1e3, d.wall_s * 1e3);
    PrintComparison(*written.comparison);
  };
  if (kin_rec) {
    request.render = [&](const testbed::outputs::RunArtefacts& r) {
      return Render(r, dir, *session, r.scene == &kin ? *kin_rec : *dyn_rec, progress);
    };
  }
  const testbed::outputs::OutputReport report = Writing(dir, [&] { return testbed::outputs::WriteOutputs(request); });
  Commit(dir);
  if (!quiet) {
    std::printf("  outputs         %s/{comparison.json,kinematic/,dynamic/}\n%s%s", out.string().c_str(),
                PlotsLine(scene, report, out / testbed::outputs::kPlotsDir).c_str(), report.rendered.c_str());
  }
  const bool failed = k.result.metrics.numerical_failure || d.result.metrics.numerical_failure;
  return failed ? kExitFailed : 0;
}

int CheckCommand(const std::vector<std::string>& scenes, const Overrides& overrides,
                 const std::string& out_dir, ProgressBar::Mode progress) {
  // Every scene is loaded and checked before any runs: a bad one is exit 2 with nothing
  // written.
  std::vector<Scene> loaded;
  for (const std::string& path : scenes) {
    loaded.push_back(testbed::scene::LoadScene(path, overrides));
    if (out_dir.empty()) continue;
    for (size_t k = 0; k + 1 < loaded.size(); ++k) {
      if (loaded[k].name != loaded.back().name) continue;
      throw testbed::config::SceneError(path, 1, 1, "name",
                                        "scene name '" + loaded.back().name + "' is also the name of " +
                                            scenes[k] + "; with --out each scene writes to DIR/<name>");
    }
  }
  std::vector<OutputDirectory> dirs;  // claimed before any run: a refusal is exit 2
  if (!out_dir.empty()) {
    for (const Scene& scene : loaded) {
      dirs.push_back(OutputDirectory::Claim(std::filesystem::path(out_dir) / scene.name, RunNames(false)));
    }
  }
  int failed = 0;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string& path = scenes[i];
    const Scene& scene = loaded[i];
    if (scene.expect.empty()) {
      std::printf("SKIP %s: no expect: block\n", path.c_str());
      continue;
    }
    const Timed run = RunTimed(scene, progress, scene.name);
    if (!out_dir.empty()) {  // no plots: check never draws
      OutputDirectory& dir = dirs[i];
      Writing(dir, [&] { return testbed::outputs::WriteOutputs({{{dir.staging(), &scene, &run.result, ""}}}); });
      Commit(dir);
    }
    const std::vector<std::string> failures =
        testbed::outputs::CheckExpectations(scene.expect, run.result.metrics);
    if (failures.empty()) {
      std::printf("PASS %s\n", path.c_str());
      continue;
    }
    ++failed;
    for (const std::string& f : failures) std::printf("FAIL %s: %s\n", path.c_str(), f.c_str());
  }
  std::printf("%zu scene(s), %d failed\n", scenes.size(), failed);
  return failed == 0 ? 0 : kExitFailed;
}

// The figures of several runs on one set of axes: each RUN_DIR is what `run` (or one plant
// of `compare`) wrote; obstacles, start and goal are the first run's.
int OverlayCommand(const std::vector<std::string>& run_dirs, const std::string& out_dir, bool quiet) {
  std::vector<testbed::outputs::RunOnDisk> runs;
  for (const std::string& d : run_dirs) runs.push_back(testbed::outputs::ReadRunDirectory(d));
  Scene scene = runs.front().scene;
  for (const auto& r : runs) scene.duration = std::max(scene.duration, r.scene.duration);
  const std::string first_name = scene.name;
  scene.name = "overlay of " + std::to_string(runs.size()) + " runs";  // the figures' titles
  std::vector<testbed::outputs::PlotRun> plotted;
  for (size_t k = 0; k < runs.size(); ++k) {
    // The legend: the scene's name, with its plant or position when that is not enough.
    std::string label = runs[k].scene.name;
    const auto same_name = [&](const testbed::outputs::RunOnDisk& o) { return o.scene.name == runs[k].scene.name; };
    if (std::count_if(runs.begin(), runs.end(), same_name) > 1) {
      label += " (" + std::string(ToString(runs[k].scene.plant)) + ", " + run_dirs[k] + ")";
    }
    plotted.push_back({label, &runs[k].result});
  }
  const std::filesystem::path out =
      out_dir.empty() ? std::filesystem::path("out") / ("overlay-" + first_name) : std::filesystem::path(out_dir);
  OutputDirectory dir = OutputDirectory::Claim(out, testbed::outputs::PlotFileNames(scene, plotted));  // refused: exit 2
  Writing(dir, [&] { return testbed::outputs::WritePlots(scene, plotted, dir.staging()); });
  Commit(dir);
  if (!quiet) {
    std::printf("overlay of %zu runs\n", runs.size());
    for (const auto& p : plotted) std::printf("  %s\n", p.label.c_str());
    testbed::outputs::OutputReport report;
    report.plots = true;
    std::printf("%s", PlotsLine(scene, report, out).c_str());
  }
  return 0;
}

// The effective scene as canonical YAML on stdout: loading it gives the same scene, and its
// FNV-1a hash is the scene_hash of the scene's metrics.json.
int ExportCommand(const std::string& scene_path, const Overrides& overrides) {
  const Scene scene = testbed::scene::LoadScene(scene_path, overrides);
  std::printf("# The effective scene of %s (testbed export); scene_hash %s\n%s", scene_path.c_str(),
              testbed::scene::SceneHash(scene).c_str(),
              testbed::scene::CanonicalSceneYaml(scene).c_str());
  return 0;
}

// Every key of the scene format as Markdown tables (docs/scene-format.md holds them).
int SchemaCommand() {
  testbed::config::DocTables tables;
  SchemaOf(testbed::config::Tag<Scene>{}).Document("", "", &tables);
  std::printf("%s", testbed::config::MarkdownTables(tables).c_str());
  return 0;
}

// --set, --unset and the options that are shorthands for them, in the order given.
void AddOverrideOptions(CLI::App* command, Overrides* overrides) {
  command
      ->add_option_function<std::vector<std::string>>(
          "--set", [](const std::vector<std::string>&) {},
          "Override a scene key: KEY=VALUE, VALUE in YAML (a map or sequence replaces the whole "
          "subtree), e.g. --set controller.cost=ppf, --set 'controller={type: lqr}', "
          "--set obstacles[0].motion.velocity=[0,-0.2]; repeatable, applied in order")
      ->each([overrides](const std::string& v) { overrides->push_back(testbed::config::Set(v)); })
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  command
      ->add_option_function<std::vector<std::string>>(
          "--unset", [](const std::vector<std::string>&) {},
          "Remove a scene key (its default applies), e.g. --unset controller.apf; repeatable")
      ->each([overrides](const std::string& v) { overrides->push_back(testbed::config::Unset(v)); })
      ->type_name("KEY")
      ->allow_extra_args(false);
}

void AddPlantOption(CLI::App* command, Overrides* overrides) {
  command
      ->add_option_function<std::string>(
          "--plant", [](const std::string&) {}, "Override the scene's plant (same as --set plant=...)")
      ->each([overrides](const std::string& v) {
        overrides->push_back(testbed::config::Set("plant=" + v, "--plant " + v));
      })
      ->check(CLI::IsMember(testbed::scene::kPlantTypeNames.Names()));
}

// --render and --no-plots: shorthands for output keys.
void AddOutputFlags(CLI::App* command, Overrides* overrides, const std::string& render_help) {
  command->add_flag_callback(
      "--no-plots", [overrides] { overrides->push_back(testbed::config::Set("output.plots=false", "--no-plots")); },
      "Do not draw plots/ (gnuplot); same as --set output.plots=false");
  command->add_flag_callback(
      "--render",
      [overrides] { overrides->push_back(testbed::config::Set("output.render.enabled=true", "--render")); },
      render_help);
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f, prlimit --fsize) then fails the write with EFBIG, which
  // is reported, instead of killing the process half-way; children inherit this.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"SDRE-APF obstacle-avoidance testbed for car-like robots.\n"
               "Exit codes: 0 success, 1 run failed or expectation not met, 2 bad input, 3 a bug "
               "in the testbed."};
  app.set_version_flag("--version", "testbed 0.1.0");
  app.require_subcommand(1);
  Overrides overrides;  // one command runs, so its options can share the list
  std::string assets = testbed::app::DefaultAssetDir().string();
  const auto add_assets = [&assets](CLI::App* command) {
    command
        ->add_option("--assets", assets,
                     "Mesh directory (default: $TESTBED_ASSETS, else the installation's "
                     "share/testbed/assets, else assets/ beside the executable)")
        ->check(CLI::ExistingDirectory);
  };

  std::string scene_path, out_dir;
  bool quiet = false, force_progress = false;
  const auto add_progress = [&force_progress](CLI::App* command) {
    command->add_flag("--progress", force_progress,
                      "Show progress (simulated time, rate, time left) even when stderr is not a terminal; "
                      "on a terminal it shows by itself for work longer than half a second");
  };
  CLI::App* run = app.add_subcommand(
      "run", "Run one scene; write metrics.json, trajectory.csv, plots/ and, with --render, video.mp4 and frames/");
  run->add_option("scene", scene_path, "Scene file (YAML, see docs/scene-format.md; - reads standard input)")
      ->required();
  run->add_option("--out,-o", out_dir, "Output directory (default: out/<scene name>)");
  AddPlantOption(run, &overrides);
  AddOverrideOptions(run, &overrides);
  run->add_flag("--quiet,-q", quiet, "Print nothing on success (no progress either)");
  add_progress(run);
  AddOutputFlags(run, &overrides,
                 "Render the run (OSMesa): video.mp4 and frames/ as the scene's output.render says "
                 "(same as --set output.render.enabled=true)");
  add_assets(run);

  std::vector<std::string> check_scenes;
  std::string check_out;
  CLI::App* check = app.add_subcommand("check", "Run scenes and compare with their expect: blocks");
  check->add_option("scenes", check_scenes, "Scene files (YAML)")->required();
  check->add_option("--out,-o", check_out, "Also write each run's outputs to DIR/<scene name>");
  AddOverrideOptions(check, &overrides);
  add_progress(check);

  std::string compare_scene, compare_out;
  CLI::App* compare = app.add_subcommand(
      "compare", "Run one scene on the kinematic and the dynamic plant; write both runs and comparison.json");
  compare->add_option("scene", compare_scene, "Scene file (YAML)")->required();
  compare->add_option("--out,-o", compare_out,
                      "Output directory (default: out/<scene name>-compare): kinematic/, dynamic/, comparison.json");
  AddOverrideOptions(compare, &overrides);
  compare->add_flag("--quiet,-q", quiet, "Print nothing on success (no progress either)");
  add_progress(compare);
  AddOutputFlags(compare, &overrides,
                 "Render both runs (OSMesa): kinematic/ and dynamic/ each get video.mp4 and frames/ "
                 "(same as --set output.render.enabled=true)");
  add_assets(compare);

  std::string export_scene;
  CLI::App* exporter = app.add_subcommand(
      "export", "Print the effective scene (the file with its overrides, every default filled in) as "
                "canonical YAML; metrics.json's scene_hash is the FNV-1a hash of this text");
  exporter->add_option("scene", export_scene, "Scene file (YAML)")->required();
  AddPlantOption(exporter, &overrides);
  AddOverrideOptions(exporter, &overrides);

  std::vector<std::string> overlay_dirs;
  std::string overlay_out;
  CLI::App* overlay = app.add_subcommand(
      "overlay", "Draw several runs' figures on one set of axes (route, position, state, input, clearance), "
                 "each run labelled by its scene's name");
  overlay->add_option("runs", overlay_dirs, "Run output directories (as `run` wrote them: scene.yaml, "
                                            "trajectory.csv, metrics.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  overlay->add_option("--out,-o", overlay_out, "Output directory for the figures (default: out/overlay-<first scene name>)");
  overlay->add_flag("--quiet,-q", quiet, "Print nothing on success");

  testbed::app::SweepArgs sweep_args;
  CLI::App* sweep = testbed::app::AddSweepCommand(&app, &sweep_args);

  CLI::App* schema = app.add_subcommand(
      "schema", "Print every key of the scene format (type, unit, default, constraints) as Markdown tables");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    const ProgressBar::Mode progress =
        quiet ? ProgressBar::Mode::kOff : (force_progress ? ProgressBar::Mode::kForced : ProgressBar::Mode::kAuto);
    if (*run) return RunCommand(scene_path, overrides, out_dir, quiet, progress, assets);
    if (*compare) return CompareCommand(compare_scene, overrides, compare_out, quiet, progress, assets);
    if (*exporter) return ExportCommand(export_scene, overrides);
    if (*overlay) return OverlayCommand(overlay_dirs, overlay_out, quiet);
    if (*schema) return SchemaCommand();
    if (*sweep) return testbed::app::RunSweepCommand(*sweep, sweep_args);
    return CheckCommand(check_scenes, overrides, check_out, progress);
  } catch (...) {
    const testbed::app::ExitReport report = testbed::app::ReportCurrentException();
    std::fprintf(stderr, "%s\n", report.message.c_str());
    return report.code;
  }
}
