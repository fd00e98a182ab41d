#pragma once
#include "drivers/laser_scan.h"
#include "drivers/stereo_frame.h"

namespace drivers {

// The nodding laser: scans come in, servo commands go out. A simulated LMS
// and a serial-port LMS with a real servo implement the same interface.
class LaserDriver {
 public:
  virtual ~LaserDriver() = default;
  // Moves the oldest unread scan into `out`; false when none is waiting.
  virtual bool next_scan(LaserScan* out) = 0;
  // Changes the nodding bounds and rate from the next servo update on.
  virtual void send(const ServoCommand& command) = 0;
};

// The stereo pair with its block matcher.
class StereoDriver {
 public:
  virtual ~StereoDriver() = default;
  // Moves the oldest unread frame into `out`; false when none is waiting.
  virtual bool next_frame(StereoFrame* out) = 0;
};

}  // namespace drivers
