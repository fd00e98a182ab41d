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
  // The picture `camera` takes now, written as NAME.png, against the golden
  // (a difference image beside it on failure; the golden written instead
  // when goldens are being updated).
  struct GoldenOutcome {
    bool passed = false;
    std::string message;   // what was compared and how it came out
    std::string snapshot;  // the picture's file
  };
  std::function<GoldenOutcome(const std::string& name, const MatchesGolden& check)> match_golden;
};

}  // namespace sim
