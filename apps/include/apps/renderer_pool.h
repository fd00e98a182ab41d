#pragma once
// Off-screen renderers by image size, made on first use and kept: a run's
// snapshots share them, and a sweep's worker (or, with --process-per-run,
// the sweep before it forks its runs) makes them first, so that each run
// finds OSMesa's context made and its shaders compiled (about 0.2 s of a
// run that takes a picture, as a fresh process without Mesa's shader cache).
#include <map>
#include <memory>
#include <utility>

#include "render/renderer.h"
#include "sim/scenario.h"

namespace apps {

// The size of a snapshot from the renderer's cameras (a scenario's own have theirs).
constexpr int kSnapshotWidthPx = 640;
constexpr int kSnapshotHeightPx = 480;

class RendererPool {
 public:
  render::Renderer& get(int width, int height);

 private:
  std::map<std::pair<int, int>, std::unique_ptr<render::Renderer>> renderers_;
};

// llvmpipe told to draw on the calling thread, for this process and the
// processes it forks: a sweep's runs share its cores among themselves, not
// with rasterizer threads (the pixels are the same either way).
void draw_on_calling_thread();

// draw_on_calling_thread() and Mesa's shader disk cache off, for a process
// that forks after it has drawn (threads do not survive a fork, and a lock
// one held would never be released; the cache writes from a thread of its
// own). Call before any OSMesa use in the process.
void set_single_threaded_rendering();

// Makes `pool`'s default-size renderer and draws one frame of `scenario`'s
// world with every kind of overlay (and the object-ID pass if the scenario
// judges visibility), which compiles, or takes from Mesa's shader cache,
// the shaders runs use.
void warm_up(RendererPool* pool, const sim::Scenario& scenario);

// set_single_threaded_rendering(), then warm_up(): for a process that will
// fork its runs. Call before any other OSMesa use in the process.
void warm_up_for_forks(RendererPool* pool, const sim::Scenario& scenario);

}  // namespace apps
