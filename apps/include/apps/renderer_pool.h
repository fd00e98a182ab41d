#pragma once
// Off-screen renderers by image size, made on first use and kept: a run's
// snapshots share them, and a sweep makes one before it forks its runs, so
// that each run finds OSMesa's context made and its shaders compiled (about
// 0.1 s of a run that takes a picture, as a fresh process).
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

// llvmpipe told to draw on the calling thread and Mesa's shader disk cache
// off, for this process and the runs it forks (threads do not survive a
// fork, and a lock one held would never be released). Call before any OSMesa
// use in the process.
void set_single_threaded_rendering();

// Prepares `pool` for the runs a process will fork:
// set_single_threaded_rendering(), then the default-size renderer made and
// one frame of `scenario`'s world drawn with every kind of overlay and the
// object-ID pass, which compiles the shaders runs use.
// Call before any other OSMesa use in the process.
void warm_up_for_forks(RendererPool* pool, const sim::Scenario& scenario);

}  // namespace apps
