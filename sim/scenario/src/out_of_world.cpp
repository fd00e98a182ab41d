#include "out_of_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "judge_text.h"

namespace sim {

namespace {

// The highest point of a shape's bounding box placed at `pose` (world, m). A
// mesh's box need not be centred on its origin, so its corners are placed.
double top_of(const Shape& shape, const Eigen::Isometry3d& pose) {
  Eigen::Vector3d lo, hi;
  if (const auto* m = std::get_if<Mesh>(&shape.geometry)) {
    lo = m->mesh->min.cast<double>().cwiseProduct(m->scale);
    hi = m->mesh->max.cast<double>().cwiseProduct(m->scale);
  } else {
    hi = half_extents(shape.geometry);
    lo = -hi;
  }
  double top = -std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d c((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(), (corner & 4) ? hi.z() : lo.z());
    top = std::max(top, (pose * c).z());
  }
  return top;
}

}  // namespace

double lowest_floor_z(const WorldModel& world, double start_floor_z_m) {
  double lowest = start_floor_z_m;
  for (const auto& body : world.bodies) {
    if (!body.is_static) continue;
    for (const auto& shape : body.shapes) lowest = std::min(lowest, top_of(shape, body.pose * shape.pose));
  }
  return lowest;
}

OutOfWorldWatch::OutOfWorldWatch(const World& world, double lowest_floor_z_m, double depth_m)
    : world_(world), floor_z_m_(lowest_floor_z_m), depth_m_(depth_m) {
  const std::vector<BodyView> bodies = world.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].is_static || (world.has_robot() && bodies[i].name == world.robot_body_name())) continue;
    moving_.push_back(i);
    names_.push_back(bodies[i].name);
    awake_.push_back(true);  // so that the first check reads every pose
  }
}

std::optional<BodyExit> OutOfWorldWatch::check() {
  const double limit = floor_z_m_ - depth_m_;
  if (world_.has_robot()) {
    const double z = world_.robot_state().pose.translation().z();
    if (z < limit) return BodyExit{world_.robot_body_name(), true, z};
  }
  if (moving_.empty()) return std::nullopt;
  // Asleep now and at the last check: it has not moved since (whatever
  // moves a body wakes it), so its pose is not read (all poses each 10 ms
  // was 31 us a check with 800 resting cans); the rule RayCaster::sync
  // follows. Asleep now but awake then: its last pose is still to check.
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    const bool awake = world_.body_awake(moving_[k]);
    if (!awake && !awake_[k]) continue;
    awake_[k] = awake;
    const double z = world_.body_pose(moving_[k]).translation().z();
    if (z < limit) return BodyExit{names_[k], false, z};
  }
  return std::nullopt;
}

std::string OutOfWorldWatch::describe(const BodyExit& exit, drivers::TimeNs now_ns) const {
  using text::fmt;
  const std::string who = exit.is_robot ? "the robot" : "body '" + exit.body + "'";
  return who + " fell out of the world at t = " + fmt(drivers::ns_to_seconds(now_ns)) + " s, z = " + fmt(exit.z_m) + " m (more than " +
         fmt(depth_m_) + " m below the lowest floor, z = " + fmt(floor_z_m_) + " m)";
}

}  // namespace sim
