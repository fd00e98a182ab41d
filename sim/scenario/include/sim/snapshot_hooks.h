#pragma once
#include <functional>
#include <string>

#include "sim/assertions.h"

namespace sim {

// Pictures for assertions, supplied by whoever runs the scenario (the
// renderer lives outside the simulator library).
struct SnapshotHooks {
  // Writes a snapshot of the world now from `camera`; returns the file name
  // written, or "" when no renderer is attached. `failed` (null for other
  // snapshots) is the geometry of the assertion that just failed: drawn, and
  // in view.
  std::function<std::string(const std::string& name, const std::string& camera, const AssertionFigure* failed)> snapshot;
  // Pixels of `body` that `camera` sees now (object-ID pass); -1 when no renderer is attached.
  std::function<int(const std::string& camera, const std::string& body)> visible_pixels;
};

}  // namespace sim
