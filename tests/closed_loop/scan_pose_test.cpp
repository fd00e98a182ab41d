// The reactive stack gives each scan the odometry pose at the scan's own
// time (issue 12: odometry at each scan's time).
#include <gtest/gtest.h>

#include "reactive_loop.h"
#include "testing/sensor_scenes.h"

namespace nodsim_test {
namespace {

TEST(ReactiveStackScanPoses, EveryScanWhileDrivingBringsAPoseShift) {
  // Odometry at 50 Hz, scans at 75 Hz: the latest reading would repeat for
  // a third of the scans and leave the maps untransformed.
  ReactiveLoop loop(sim::test::empty_room(), {}, true);
  int updates = 0, still = 0;
  std::int64_t seen = 0;
  bool counting = false;
  // After each physics step, before the stack's tick: the update of the
  // previous tick is visible (at most one scan completes per millisecond).
  loop.loop.on_step([&](const sim::World&) {
    const perception::VirtualMaps& maps = loop.stack->maps();
    if (maps.updates() == seen) return;
    seen = maps.updates();
    if (!counting) return;
    ++updates;
    still += maps.last_shift().is_zero();
  });
  loop.go(0.3);
  loop.run_until(0.5, [] { return false; });
  counting = true;
  loop.run_until(2.0, [] { return false; });
  EXPECT_GT(loop.position().x(), 0.5);  // it drove
  EXPECT_NEAR(updates, 150, 1);         // 2 s of 13.32 ms scans
  EXPECT_EQ(still, 0);
}

}  // namespace
}  // namespace nodsim_test
