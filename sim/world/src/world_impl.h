#pragma once
// World's private parts, shared by the world_*.cpp files: the Bullet bodies
// and their build records, and World::Impl.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bullet_conversions.h"
#include "sim/mass_properties.h"
#include "sim/world.h"

namespace sim {
namespace world_detail {

// Collision margins. Bullet keeps a box's, cylinder's or sphere's margin
// inside its true surface, so a few millimetres cost no accuracy and make
// GJK contacts steady (0.2 mm made the wheels jolt the base by a degree); a
// convex hull's margin grows it outward, so hulls keep theirs small.
constexpr btScalar kPrimitiveMargin = 0.004f;  // m
constexpr btScalar kHullMargin = 0.0005f;      // m

// A placed shape with the material that governs its contacts.
struct PlacedShape {
  Eigen::Isometry3d pose;  // in the body frame
  const Geometry* geometry;
  const Material* material;
  int link = -1;  // index of the URDF link it belongs to (-1 for scene bodies)
};

// One Bullet rigid body with everything it owns.
struct Body {
  std::string name;
  std::vector<std::unique_ptr<btCollisionShape>> children;
  std::vector<std::unique_ptr<btTriangleMesh>> triangles;
  std::unique_ptr<btCompoundShape> compound;
  std::unique_ptr<btRigidBody> rigid;
  std::vector<PlacedShape> shapes;  // in the body frame, as built
  Eigen::Isometry3d com_in_body = Eigen::Isometry3d::Identity();  // principal frame in the body frame

  Eigen::Isometry3d body_pose() const { return eig(rigid->getWorldTransform()) * com_in_body.inverse(); }
};

// Links of an articulation partitioned into groups that move as one.
struct LinkGroups {
  std::vector<int> group_of_link;       // group index per link
  std::vector<int> root_link_of_group;  // first (closest to root) link per group
};

struct GroupContent {
  std::vector<PlacedShape> shapes;
  MassProperties mass;
};

struct JointLink {
  btGeneric6DofSpring2Constraint* constraint = nullptr;
  const Joint* joint = nullptr;
  int motor_index = 0;  // 0 linear x, 3 angular x
};

struct ModelRuntime {
  const ModelInstance* instance = nullptr;
  std::vector<Body*> group_bodies;
  std::map<std::string, JointLink> joints;
};

// One visual shape of a body, fixed at construction; only the body's pose
// (and, for the robot, its joint state) changes.
struct VisualSlot {
  enum class Frame {
    kBody,       // `offset` is in the body frame (a scene body's collision shape)
    kModelLink,  // `offset` is in a link fixed at `link_in_body`
    kRobotLink,  // `offset` is in robot link `robot_link`, posed by the joints
  };
  Frame frame = Frame::kBody;
  Eigen::Isometry3d link_in_body = Eigen::Isometry3d::Identity();  // kModelLink only
  int robot_link = -1;                                             // kRobotLink only
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  const Geometry* geometry = nullptr;
  std::array<double, 4> rgba{};
};

// Builds a body at `pose` (body frame in world). Static when mass is zero.
std::unique_ptr<Body> make_body(std::string name, const std::vector<PlacedShape>& shapes, const MassProperties& mass,
                                const Eigen::Isometry3d& pose);
// Exact lowest z of the shapes (Bullet's compound AABB is conservative once
// the principal axes rotate the children).
double lowest_point(const std::vector<PlacedShape>& shapes);
LinkGroups group_links(const Articulation& a, bool merge_all);
// Shapes and mass of one group, in the frame of the group's root link.
GroupContent gather_group(const Articulation& a, const LinkGroups& groups, int group,
                          const std::vector<Eigen::Isometry3d>& link_poses,
                          const std::function<const Material*(const std::string&)>& material_for);

// Free bodies and which of them are out of Bullet's world (world_dormant.cpp).
struct Dormancy {
  std::vector<Body*> free;                      // dynamic scene bodies (not the robot's, not a model's links)
  std::vector<std::size_t> index;               // free[i]'s index in World::Impl::bodies
  std::vector<btDbvtNode*> leaf;                // free[i]'s leaf in `tree` while dormant, else null
  std::vector<std::uint8_t> dormant_by_body;    // per body index
  std::size_t count = 0;                        // dormant now
  btDbvt tree;                                  // the dormant bodies' bounds
};

}  // namespace world_detail

struct World::Impl {
  using Body = world_detail::Body;

  const WorldModel& world;
  const RobotModel* robot;
  WorldOptions options;
  drivers::TimeNs time_ns = 0;
  std::int64_t steps = 0;

  // Bullet needs its parts alive in this order; members are destroyed in reverse.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;
  std::vector<std::unique_ptr<Body>> bodies;  // creation order = hash order
  world_detail::Dormancy dormancy;
  std::vector<std::unique_ptr<btGeneric6DofSpring2Constraint>> constraints;
  std::vector<world_detail::ModelRuntime> models;
  std::vector<std::vector<world_detail::VisualSlot>> visual_slots;  // per body, creation order

  // Robot state.
  Body* robot_body = nullptr;
  std::vector<int> wheel_children;  // compound child indices of the drive wheels' shapes
  RobotPlacement start;
  drivers::VelocityCommand command;
  drivers::TimeNs command_ns = 0;    // when it came (sim time), for the drive's watchdog
  double linear_mps = 0.0;     // what the base currently tracks (m/s)
  double angular_radps = 0.0;  // (rad/s)
  std::vector<double> robot_joints;  // per URDF joint (rad or m)

  Impl(const WorldModel& w, const RobotModel* r, const WorldOptions& o) : world(w), robot(r), options(o) {}
  ~Impl();

  // Building (world_build.cpp).
  const Material* material_for(const std::string& name) const;
  Body* add_body(std::unique_ptr<Body> body);
  void build_scene_body(const BodyModel& b);
  void sleep_resting_bodies();
  void add_free_body(Body* body);

  // Resting bodies out of Bullet's world (world_dormant.cpp).
  std::vector<btDbvtVolume> awake_bounds(btScalar pad) const;
  void retire_sleeping();   // after a step
  void wake_near_awake();   // before a step
  void bring_back(std::size_t free_index);
  void ensure_in_world(const Body* body);
  bool dormant(std::size_t body_index) const;
  void ray_test_dormant(const btVector3& from, const btVector3& to, btCollisionWorld::RayResultCallback* cb) const;
  void build_model(const ModelInstance& m);
  void add_joint_constraint(const ModelInstance& m, const world_detail::LinkGroups& groups,
                            const std::vector<Eigen::Isometry3d>& poses, std::size_t j,
                            world_detail::ModelRuntime* runtime);
  void build_robot();

  // The drive (world_drive.cpp).
  bool supported() const;
  void drive(double dt);
  bool command_stale() const;  // the drive's watchdog has fired
  void update_wheels(double dt);

  // Visuals (world_visuals.cpp).
  void cache_visuals();

  // Lookups (world.cpp).
  BodyState state_of(const Body& b) const;
  BodyState robot_state() const { return state_of(*robot_body); }
  Body* find_body(const std::string& name) const;
  Body* find_dynamic_body(const std::string& name) const;
  const world_detail::JointLink& joint_link(const std::string& model, const std::string& joint) const;
};

}  // namespace sim
