#pragma once
#include <filesystem>
#include <vector>

#include "sim/assertion_monitor.h"
#include "sim/runner.h"
#include "sim/world.h"
#include "stack_attachment.h"

namespace apps {

// The pictures a run takes: requested snapshots and one at each failed
// assertion, written into `out_dir` as NAME.png, and pixel counts for
// visible / not_visible. `trajectory` is the run's driven path so far and
// `stack` the robot software (for overlays); both outlive the hooks.
sim::SnapshotHooks make_snapshot_hooks(const std::filesystem::path& out_dir, const sim::World& world,
                                       const std::vector<sim::TrajectorySample>* trajectory, const AttachedStack* stack);

}  // namespace apps
