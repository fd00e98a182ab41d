#include "apps/run_files.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "drivers/pose2d.h"
#include "sim/state_hasher.h"

namespace apps {

namespace {

// NaN (nothing near, no laser) as an empty cell, which every CSV reader takes as missing.
std::string optional_number(double v) {
  if (std::isnan(v)) return "";
  std::ostringstream out;
  out << std::setprecision(9) << v;
  return out.str();
}

}  // namespace

std::string trajectory_csv(const sim::RunResult& r) {
  std::ostringstream out;
  out << std::setprecision(9);
  out << "t_s,x_m,y_m,z_m,yaw_rad,vx_mps,vy_mps,vz_mps,wz_radps,odom_x_m,odom_y_m,odom_yaw_rad,clearance_m,laser_pitch_rad\n";
  for (const auto& s : r.trajectory) {
    const auto& p = s.robot.pose;
    out << drivers::ns_to_seconds(s.stamp_ns) << "," << p.translation().x() << "," << p.translation().y() << ","
        << p.translation().z() << "," << drivers::yaw_of(p) << "," << s.robot.linear_velocity.x() << ","
        << s.robot.linear_velocity.y() << "," << s.robot.linear_velocity.z() << "," << s.robot.angular_velocity.z() << ","
        << s.odometry.pose.x_m << "," << s.odometry.pose.y_m << "," << s.odometry.pose.yaw_rad << "," << optional_number(s.clearance_m)
        << "," << optional_number(s.laser_pitch_rad) << "\n";
  }
  return out.str();
}

std::string events_log(const sim::RunResult& r) {
  std::ostringstream events;
  for (const auto& e : r.events) events << std::fixed << std::setprecision(6) << drivers::ns_to_seconds(e.stamp_ns) << " " << e.text << "\n";
  for (const auto& a : r.assertions) {
    if (a.passed) continue;
    // A result with no line is the run's own check (stays_in_world), not one of the file's.
    const std::string line = a.line > 0 ? " (line " + std::to_string(a.line) + ")" : "";
    events << std::fixed << std::setprecision(6) << drivers::ns_to_seconds(std::max<drivers::TimeNs>(a.at_ns, 0)) << " assertion failed: " << a.kind
           << line << ": " << a.message << "\n";
  }
  return events.str();
}

std::string step_hashes_text(const sim::RunResult& r) {
  std::ostringstream hashes;
  for (auto h : r.step_hashes) hashes << sim::hash_hex(h) << "\n";
  return hashes.str();
}

}  // namespace apps
