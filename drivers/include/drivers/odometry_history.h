#pragma once
#include <algorithm>
#include <cmath>
#include <deque>

#include "drivers/odometry.h"
#include "drivers/pose2d.h"
#include "drivers/sim_time.h"

namespace drivers {

// The recent odometry readings a base driver keeps, oldest first, so that a
// sensor message can be given the pose at its own stamp (pose_at) rather
// than the latest published one: the laser's 75 Hz scans fall between the
// base's 50 Hz readings (issue 12: "odometry at each scan's time").
// Bounded by time, not count, so the span holds at any publication rate.
class OdometryHistory {
 public:
  explicit OdometryHistory(TimeNs span_ns = kNsPerSecond) : span_ns_(span_ns) {}

  // Appends a reading and drops those older than the newest minus the span.
  // A reading with the newest's stamp replaces it (a re-publication); an
  // older one is ignored: stamps never go back.
  void push(const Odometry& reading) {
    if (!readings_.empty() && reading.stamp_ns < readings_.back().stamp_ns) return;
    if (!readings_.empty() && reading.stamp_ns == readings_.back().stamp_ns) readings_.pop_back();
    readings_.push_back(reading);
    while (readings_.front().stamp_ns < reading.stamp_ns - span_ns_) readings_.pop_front();
  }

  bool empty() const { return readings_.empty(); }
  std::size_t size() const { return readings_.size(); }
  const Odometry& operator[](std::size_t i) const { return readings_[i]; }  // 0 is the oldest
  const Odometry& newest() const { return readings_.back(); }                // @pre !empty()
  TimeNs span_ns() const { return span_ns_; }

 private:
  TimeNs span_ns_;                 // how far back readings are kept (ns)
  std::deque<Odometry> readings_;  // stamps strictly increasing
};

// The base pose at `stamp_ns` from the readings around it:
//  - between two readings, linear in x and y and in yaw by angle_diff (the
//    readings' yaws are wrapped; the shortest turn between them is the one
//    the base made in 20 ms);
//  - after the newest, extrapolated with the newest's twist (a constant-
//    curvature arc, heading taken at mid-interval as wheel odometry
//    integrates), for at most one publication period (the interval between
//    the two newest readings): the next reading is due by then, and a
//    driver that has gone quiet longer may have stopped the base, so the
//    pose is held rather than driven on by a stale twist;
//  - before the oldest, the oldest (held, not extrapolated backwards).
// An empty history gives the origin. Pure and deterministic: one fixed
// order of arithmetic, no clock.
inline Pose2D pose_at(const OdometryHistory& h, TimeNs stamp_ns) {
  if (h.empty()) return {};
  const Odometry& newest = h.newest();
  if (stamp_ns >= newest.stamp_ns) {
    if (h.size() < 2) return newest.pose;
    const TimeNs period_ns = newest.stamp_ns - h[h.size() - 2].stamp_ns;
    const double dt = ns_to_seconds(std::min(stamp_ns - newest.stamp_ns, period_ns));
    const double dyaw = newest.angular_radps * dt, ds = newest.linear_mps * dt;
    const double mid = newest.pose.yaw_rad + dyaw / 2;
    return {newest.pose.x_m + ds * std::cos(mid), newest.pose.y_m + ds * std::sin(mid), newest.pose.yaw_rad + dyaw};
  }
  if (stamp_ns <= h[0].stamp_ns) return h[0].pose;
  // The first reading after the stamp; the one before it exists (above).
  std::size_t lo = 0, hi = h.size() - 1;  // h[lo] < stamp <= ... ; h[hi] > stamp
  while (hi - lo > 1) {
    const std::size_t m = lo + (hi - lo) / 2;
    if (h[m].stamp_ns <= stamp_ns) lo = m;
    else hi = m;
  }
  const Odometry &a = h[lo], &b = h[hi];
  const double f = static_cast<double>(stamp_ns - a.stamp_ns) / static_cast<double>(b.stamp_ns - a.stamp_ns);
  return {a.pose.x_m + f * (b.pose.x_m - a.pose.x_m), a.pose.y_m + f * (b.pose.y_m - a.pose.y_m),
          a.pose.yaw_rad + f * angle_diff(b.pose.yaw_rad, a.pose.yaw_rad)};
}

}  // namespace drivers
