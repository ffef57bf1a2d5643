// Frames per second of the OSMesa renderer (llvmpipe) on the paper's constant-velocity
// scene, at 640x480 and 1280x720: render only (draw + MSAA resolve + readback), and
// render + H.264 encode through ffmpeg. The render-only 640x480 run is the reference for
// the ratios.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "engine/scene_loader.h"
#include "engine/simulation.h"
#include "render/gl_context.h"
#include "render/renderer.h"
#include "render/run_recorder.h"
#include "render/video_encoder.h"

namespace {

namespace fs = std::filesystem;
using namespace testbed;

struct Recorded {
  engine::Scene scene;
  std::unique_ptr<render::RunRecorder> recorder;
};

const Recorded& Run() {
  static const Recorded r = [] {
    Recorded out;
    out.scene = engine::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf.yaml");
    out.scene.output.render.fps = 30.0;
    out.recorder = std::make_unique<render::RunRecorder>(out.scene);
    engine::RunScene(out.scene, out.recorder.get());
    return out;
  }();
  return r;
}

void BM_Render(benchmark::State& state) {
  const Recorded& r = Run();
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const bool encode = state.range(2) != 0;
  const auto context = render::CreateOsMesaContext();
  render::RenderConfig config;
  config.width = w;
  config.height = h;
  config.bounds = render::RunBounds(r.scene, r.recorder->frames());
  config.assets = fs::path(TESTBED_SOURCE_DIR) / "assets";
  render::Renderer renderer(config, r.scene, context.get());
  const fs::path video = fs::temp_directory_path() / ("render_bench_" + std::to_string(getpid()) + ".mp4");
  std::unique_ptr<render::VideoEncoder> encoder;
  if (encode) encoder = std::make_unique<render::VideoEncoder>(video, w, h, 30.0);
  const auto& frames = r.recorder->frames();
  size_t k = 0;
  for (auto _ : state) {
    const render::Image img = renderer.Render(render::SnapshotAt(r.scene, frames, k));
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
BENCHMARK(BM_Render)->Args({640, 480, 0})->Args({1280, 720, 0})->Args({640, 480, 1})->Args({1280, 720, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
