#pragma once
#include <filesystem>
#include <memory>
#include <vector>

#include "sim/assertion_monitor.h"
#include "sim/runner.h"
#include "sim/scenario.h"
#include "sim/world.h"
#include "apps/renderer_pool.h"
#include "apps/stack_attachment.h"

namespace apps {

// The pictures a run takes with the off-screen renderer: requested
// snapshots and one at each failed assertion, written into `out_dir` as
// NAME.png (640 x 480, the stack's overlays on top), and the object-ID
// pass's pixel counts for visible / not_visible. The renderers come from
// `renderers` (null: a pool of the run's own), each made on first use.
// `trajectory` (the driven path so far) and `stack` outlive the hooks. A bad
// camera name is a LoadError naming the scenario.
sim::SnapshotHooks make_snapshot_hooks(const std::filesystem::path& out_dir, const sim::Scenario& scenario,
                                       const sim::World& world, const std::vector<sim::TrajectorySample>* trajectory,
                                       const AttachedStack* stack, std::shared_ptr<RendererPool> renderers = nullptr);

}  // namespace apps
