// Frames per second of the OSMesa renderer (llvmpipe, 4x MSAA) on the paper's
// constant-velocity scene: render only (draw + MSAA resolve + readback) for each camera
// (top-down, chase, perspective) at 640x480 and 1280x720, and render + H.264 encode
// through ffmpeg (top-down). BM_LongRun renders a 120 s run at 30 fps once and reports the
// rate over its first and its last 300 frames: with trails appended frame by frame, the
// two agree (each frame used to rebuild every trail from the start).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "engine/simulation.h"
#include "render/gl_context.h"
#include "render/renderer.h"
#include "render/run_recorder.h"
#include "render/video_encoder.h"
#include "scene/scene_loader.h"

namespace {

namespace fs = std::filesystem;
using namespace testbed;

struct Recorded {
  scene::Scene scene;
  std::unique_ptr<render::RunRecorder> recorder;
};

Recorded Record(double duration) {
  Recorded out;
  out.scene = scene::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf.yaml");
  out.scene.output.render.fps = 30.0;
  out.scene.duration = duration;
  out.recorder = std::make_unique<render::RunRecorder>(out.scene);
  engine::RunScene(out.scene, out.recorder.get());
  return out;
}

const Recorded& Run() {
  static const Recorded r = Record(10.0);
  return r;
}

const config::CameraMode kCameras[] = {config::CameraMode::kTopDown, config::CameraMode::kChase,
                                       config::CameraMode::kPerspective};

void BM_Render(benchmark::State& state) {
  const Recorded& r = Run();
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const bool encode = state.range(2) != 0;
  const auto context = render::CreateOsMesaContext();
  render::RenderConfig config;
  config.width = w;
  config.height = h;
  config.bounds = render::RunBounds(r.scene, r.recorder->frames(), std::nullopt);
  config.assets = fs::path(TESTBED_SOURCE_DIR) / "assets";
  config.camera = kCameras[state.range(3)];
  render::Renderer renderer(config, r.scene, context.get());
  const fs::path video = fs::temp_directory_path() / ("render_bench_" + std::to_string(getpid()) + ".mp4");
  std::unique_ptr<render::VideoEncoder> encoder;
  if (encode) encoder = std::make_unique<render::VideoEncoder>(video, w, h, 30.0);
  const auto& frames = r.recorder->frames();
  size_t k = 0;
  render::WorldSnapshot world;
  for (auto _ : state) {
    world = k == 0 ? render::SnapshotAt(r.scene, frames, 0) : render::NextSnapshot(r.scene, frames, k, std::move(world));
    const render::Image img = renderer.Render(world);
    if (encoder) encoder->Add(img);
    benchmark::DoNotOptimize(img.rgb.data());
    k = (k + 1) % frames.size();
  }
  if (encoder) {
    encoder->Finish();
    fs::remove(video);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render)
    ->ArgNames({"w", "h", "encode", "camera"})
    ->Args({640, 480, 0, 0})->Args({1280, 720, 0, 0})->Args({1280, 720, 0, 1})->Args({1280, 720, 0, 2})
    ->Args({640, 480, 1, 0})->Args({1280, 720, 1, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LongRun(benchmark::State& state) {
  static const Recorded r = Record(120.0);
  const auto context = render::CreateOsMesaContext();
  render::RenderConfig config;
  config.width = 1280;
  config.height = 720;
  config.bounds = render::RunBounds(r.scene, r.recorder->frames(), std::nullopt);
  config.assets = fs::path(TESTBED_SOURCE_DIR) / "assets";
  const auto& frames = r.recorder->frames();
  constexpr size_t kWindow = 300;
  double first = 0, last = 0;  // s
  for (auto _ : state) {
    render::Renderer renderer(config, r.scene, context.get());
    render::WorldSnapshot world;
    for (size_t k = 0; k < frames.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      world = render::NextSnapshot(r.scene, frames, k, std::move(world));
      benchmark::DoNotOptimize(renderer.Render(world).rgb.data());
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (k < kWindow) first += s;
      if (k + kWindow >= frames.size()) last += s;
    }
  }
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["fps_first_300"] = static_cast<double>(kWindow * state.iterations()) / first;
  state.counters["fps_last_300"] = static_cast<double>(kWindow * state.iterations()) / last;
  state.counters["last_over_first"] = last / first;
}
BENCHMARK(BM_LongRun)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
