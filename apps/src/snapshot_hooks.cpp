#include "snapshot_hooks.h"

#include "plan_view.h"

namespace apps {

sim::SnapshotHooks make_snapshot_hooks(const std::filesystem::path& out_dir, const sim::World& world,
                                       const std::vector<sim::TrajectorySample>* trajectory, const AttachedStack* /*stack*/) {
  sim::SnapshotHooks hooks;
  hooks.snapshot = [out_dir, &world, trajectory](const std::string& name, const std::string& /*camera*/) {
    const std::string file = name + ".png";
    write_plan_view_png(out_dir / file, world, *trajectory);
    return file;
  };
  return hooks;
}

}  // namespace apps
