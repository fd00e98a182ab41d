#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/odometry.h"
#include "drivers/pose2d.h"
#include "drivers/sim_time.h"
#include "drivers/velocity_command.h"
#include "sim/robot_model.h"
#include "sim/world_model.h"

namespace sim {

struct WorldOptions {
  drivers::TimeNs step_ns = drivers::kNsPerMillisecond;  // fixed physics step (ns)
};

// Where the robot starts: its pose on the floor and the floor's height there.
struct RobotPlacement {
  drivers::Pose2D pose;  // base_link in the world plane (m, rad)
  double floor_z_m = 0.0;  // height of the floor under the robot (m)
};

struct BodyState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // body frame in the world (m)
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   // of the centre of mass, world axes (m/s)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // world axes (rad/s)
};

// A collision shape where it is now; points into the models.
struct PlacedGeometry {
  std::string body;                                        // name of the body it belongs to
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // shape frame in the world (m)
  const Geometry* geometry = nullptr;
  const Material* material = nullptr;
};

// A body as built: what a ray caster or renderer mirrors.
struct BodyView {
  std::string name;
  bool is_static = true;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // body frame in the world (m)
  std::vector<PlacedGeometry> shapes;                      // poses in the body frame
};

// A visual shape where it is now, for the renderer: URDF <visual>s for
// furniture and the robot (posed with the current joint state), collision
// shapes and their material colour for scene bodies (which have no other).
struct PlacedVisual {
  std::string body;                                        // name of the body it moves with
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // shape frame in the world (m)
  const Geometry* geometry = nullptr;                      // points into the models
  std::array<double, 4> rgba = {0.7, 0.7, 0.7, 1.0};       // colour, each in [0, 1]
};

// What Bullet's own ray test found (the reference nodsim's caster is checked against).
struct BulletRayHit {
  bool hit = false;
  double range_m = 0.0;                                // from the ray origin (m)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // world, unit
  std::string body;
};

// The mutable simulation: a Bullet world built from immutable models, stepped
// at a fixed period. Nothing here reads a clock; time is the step count.
//
// The robot is one rigid body (all of its URDF links); its base tracks the
// commanded (v, w) within the drive's acceleration limits while its wheels
// touch ground, so it pushes what it meets and falls where the floor ends.
// Its movable joints (wheels, the laser's tilt) are kinematic.
// Furniture from URDF gets one body per group of fixed-joined links and a
// constraint with a position servo per movable joint (drawers, doors).
class World {
 public:
  // The models must outlive the World. `robot` may be null (a scene only).
  World(const WorldModel& world, const RobotModel* robot, const RobotPlacement& start,
        const WorldOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Advances by one fixed step.
  void step();
  drivers::TimeNs time_ns() const;
  drivers::TimeNs step_ns() const;
  std::int64_t steps() const;

  void set_velocity_command(const drivers::VelocityCommand& command);
  // No command came for the drive's command_timeout: the base is braking
  // to a stop (robot.yaml drive.command_timeout; false without one).
  bool base_watchdog_stopped() const;
  // Drives a furniture joint toward `position` (rad or m) at its URDF speed
  // limit; clamped to the joint's limits. Throws std::invalid_argument for an
  // unknown model or joint.
  void set_joint_target(const std::string& model, const std::string& joint, double position);
  double joint_position(const std::string& model, const std::string& joint) const;

  // FNV-1a over the bit patterns of every body's pose and velocity, the
  // robot's drive and joint state, and the time.
  std::uint64_t state_hash() const;

  std::vector<std::string> body_names() const;  // in creation order
  std::vector<PlacedGeometry> shapes() const;    // every collision shape, in the world
  std::vector<BodyView> bodies() const;          // in creation order
  std::vector<Eigen::Isometry3d> body_poses() const;  // in creation order, cheap
  // One body's pose, by creation index (m); and whether Bullet has it awake.
  // An asleep body does not move until something wakes it (a contact, or
  // set_body_pose, set_body_velocity or a joint command, which all do).
  Eigen::Isometry3d body_pose(std::size_t index) const;
  bool body_awake(std::size_t index) const;

  // One plain Bullet rayTest from `origin` along unit `direction` up to
  // `max_range_m`; the robot's own body is skipped unless `include_robot`.
  BulletRayHit bullet_ray_test(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range_m,
                               bool include_robot = false) const;
  BodyState body_state(const std::string& name) const;  // throws std::invalid_argument
  bool has_robot() const;
  const std::string& robot_body_name() const;
  BodyState robot_state() const;  // base_link frame
  drivers::Odometry odometry() const;  // exact: the true base motion since the start
  double robot_joint_position(const std::string& joint) const;
  bool robot_has_joint(const std::string& joint) const;
  // Sets a kinematic robot joint (the laser's pitch servo); throws
  // std::invalid_argument for an unknown joint or one of the drive wheels.
  void set_robot_joint_position(const std::string& joint, double position);
  // Pose of a robot link in the base_link frame, for the current joint state.
  Eigen::Isometry3d robot_link_in_base(const std::string& link) const;
  const RobotModel& robot_model() const;
  bool robot_supported() const;  // some contact holds the robot from below
  // Bodies touching the robot after the last step (contact points at or
  // within 1 mm), in creation order; the floor it stands on included.
  std::vector<std::string> robot_contacts() const;
  // Every visual shape, placed in the world now, in body creation order.
  std::vector<PlacedVisual> visuals() const;

  // Scenario events: puts a dynamic body at `pose` (body frame in the world)
  // at rest, or sets its velocity (m/s, rad/s; world axes). Throws
  // std::invalid_argument for an unknown or static body.
  void set_body_pose(const std::string& name, const Eigen::Isometry3d& pose);
  void set_body_velocity(const std::string& name, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);
  // World-axis bounds of a body's collision shapes where it is now (m).
  Eigen::AlignedBox3d body_bounds(const std::string& name) const;
  Eigen::AlignedBox3d body_bounds(std::size_t index) const;  // index into bodies(): no search by name
  // Closest distance between the robot's collision shapes and a body's (m),
  // by GJK on each convex pair; 0 when they touch or overlap.
  double robot_clearance(const std::string& body) const;
  double robot_clearance(std::size_t index) const;  // index into bodies()
  // The robot's footprint: the corners of its collision shapes' bounding box
  // in base_link, projected to the floor, where the robot is now (world, m).
  // Counter-clockwise from front left.
  std::array<Eigen::Vector2d, 4> robot_footprint() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
