// The World's core: construction, the fixed step, time, the state hash,
// furniture joints, the robot's kinematic joints and scenario events.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/state_hasher.h"
#include "world_impl.h"

namespace sim {

using world_detail::Body;

namespace {

constexpr int kCollisionPoolSize = 256;

// Only x, y, z: a btVector3's fourth float is padding with no defined value.
void add_vector(const btVector3& v, StateHasher* h) {
  h->add(v.x());
  h->add(v.y());
  h->add(v.z());
}

// Bullet's world, but an asleep body's motion is not predicted each step.
// Bullet predicts every non-static body's transform before collision
// detection, asleep or not; an asleep body has zero velocity, and its
// prediction (the interpolation transform) is read only by the continuous
// AABB update and the motion states, both of which skip asleep bodies. A
// body woken in a step is predicted from the next one on, before anything
// reads it. With hundreds of resting bodies this loop was the largest cost
// of a step (bench/resting_cans.py).
class SleepAwareDynamicsWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

 protected:
  void predictUnconstraintMotion(btScalar time_step) override {
    for (int i = 0; i < m_nonStaticRigidBodies.size(); i++) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      if (body->isStaticOrKinematicObject() || !body->isActive()) continue;
      body->applyDamping(time_step);
      body->predictIntegratedTransform(time_step, body->getInterpolationWorldTransform());
    }
  }
};

}  // namespace

World::World(const WorldModel& world, const RobotModel* robot, const RobotPlacement& start,
             const WorldOptions& options)
    : impl_(std::make_unique<Impl>(world, robot, options)) {
  if (options.step_ns <= 0) throw std::invalid_argument("World: step_ns must be positive");
  Impl& s = *impl_;
  s.start = start;
  // Bullet's default pools hold 4096 manifolds and 4096 algorithms, 3.6 MB
  // written through when the world is made: in a sweep's forked run that was
  // a fifth of its page faults, each dear in a VM. A pool that runs out falls
  // back to the heap (btCollisionDispatcher), so the size bounds no scene.
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = kCollisionPoolSize;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = kCollisionPoolSize;
  s.config = std::make_unique<btDefaultCollisionConfiguration>(pools);
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  s.dynamics = std::make_unique<SleepAwareDynamicsWorld>(s.dispatcher.get(), s.broadphase.get(), s.solver.get(), s.config.get());
  s.dynamics->setGravity(bt(world.gravity));
  // A sleeping body's bounds cannot change: Bullet need not recompute them
  // every step (by default it does, for every body).
  s.dynamics->setForceUpdateAllAabbs(false);
  for (const auto& b : world.bodies) s.build_scene_body(b);
  for (const auto& m : world.models) s.build_model(m);
  if (robot != nullptr) s.build_robot();
  s.sleep_resting_bodies();
  s.cache_visuals();
}

World::~World() = default;

World::Impl::~Impl() {
  if (dynamics) {
    for (auto& c : constraints) dynamics->removeConstraint(c.get());
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      if (!dormant(i)) dynamics->removeRigidBody(bodies[i]->rigid.get());
    }
  }
}

void World::step() {
  Impl& s = *impl_;
  const double dt = drivers::ns_to_seconds(s.options.step_ns);
  if (s.robot_body) s.drive(dt);
  s.wake_near_awake();
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  s.dynamics->stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt));
  s.retire_sleeping();
  if (s.robot_body) s.update_wheels(dt);
  ++s.steps;
  s.time_ns = s.steps * s.options.step_ns;
}

drivers::TimeNs World::time_ns() const { return impl_->time_ns; }
drivers::TimeNs World::step_ns() const { return impl_->options.step_ns; }
std::int64_t World::steps() const { return impl_->steps; }

void World::set_joint_target(const std::string& model, const std::string& joint, double position) {
  const world_detail::JointLink& link = impl_->joint_link(model, joint);
  if (!std::isfinite(position)) throw std::invalid_argument("joint target must be finite");
  if (link.joint->type != JointType::kContinuous) position = std::clamp(position, link.joint->lower, link.joint->upper);
  link.constraint->setServoTarget(link.motor_index, static_cast<btScalar>(position));
  link.constraint->getRigidBodyA().activate(true);
  link.constraint->getRigidBodyB().activate(true);
}

double World::joint_position(const std::string& model, const std::string& joint) const {
  const world_detail::JointLink& link = impl_->joint_link(model, joint);
  link.constraint->calculateTransforms();
  return link.motor_index == 0 ? link.constraint->getRelativePivotPosition(0) : link.constraint->getAngle(0);
}

std::uint64_t World::state_hash() const {
  const Impl& s = *impl_;
  StateHasher h;
  h.add(s.time_ns);
  for (const auto& b : s.bodies) {
    const btTransform& t = b->rigid->getWorldTransform();
    for (int r = 0; r < 3; ++r) add_vector(t.getBasis()[r], &h);
    add_vector(t.getOrigin(), &h);
    add_vector(b->rigid->getLinearVelocity(), &h);
    add_vector(b->rigid->getAngularVelocity(), &h);
  }
  h.add(s.linear_mps);
  h.add(s.angular_radps);
  for (double q : s.robot_joints) h.add(q);
  return h.value();
}

bool World::has_robot() const { return impl_->robot_body != nullptr; }

const std::string& World::robot_body_name() const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  return impl_->robot_body->name;
}

BodyState World::robot_state() const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  return impl_->robot_state();
}

double World::robot_joint_position(const std::string& joint) const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  const int j = impl_->robot->articulation->joint_index(joint);
  if (j < 0) throw std::invalid_argument("robot has no joint '" + joint + "'");
  return impl_->robot_joints[static_cast<std::size_t>(j)];
}

bool World::robot_has_joint(const std::string& joint) const {
  return has_robot() && impl_->robot->articulation->joint_index(joint) >= 0;
}

void World::set_robot_joint_position(const std::string& joint, double position) {
  if (!has_robot()) throw std::logic_error("World has no robot");
  const RobotModel& r = *impl_->robot;
  const int j = r.articulation->joint_index(joint);
  if (j < 0) throw std::invalid_argument("robot has no joint '" + joint + "'");
  if (j == r.left_wheel || j == r.right_wheel) throw std::invalid_argument("joint '" + joint + "' is a drive wheel");
  if (!std::isfinite(position)) throw std::invalid_argument("joint position must be finite");
  const Joint& spec = r.articulation->joints[static_cast<std::size_t>(j)];
  if (spec.type == JointType::kRevolute || spec.type == JointType::kPrismatic) position = std::clamp(position, spec.lower, spec.upper);
  impl_->robot_joints[static_cast<std::size_t>(j)] = position;
}

Eigen::Isometry3d World::robot_link_in_base(const std::string& link) const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  const Articulation& a = *impl_->robot->articulation;
  const int l = a.link_index(link);
  if (l < 0) throw std::invalid_argument("robot has no link '" + link + "'");
  return a.link_poses(impl_->robot_joints)[static_cast<std::size_t>(l)];
}

const RobotModel& World::robot_model() const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  return *impl_->robot;
}

void World::set_body_pose(const std::string& name, const Eigen::Isometry3d& pose) {
  Body* b = impl_->find_dynamic_body(name);
  impl_->ensure_in_world(b);
  b->rigid->setWorldTransform(bt(pose * b->com_in_body));
  b->rigid->setInterpolationWorldTransform(b->rigid->getWorldTransform());
  b->rigid->setLinearVelocity(btVector3(0, 0, 0));
  b->rigid->setAngularVelocity(btVector3(0, 0, 0));
  b->rigid->activate(true);
}

void World::set_body_velocity(const std::string& name, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  Body* b = impl_->find_dynamic_body(name);
  impl_->ensure_in_world(b);
  b->rigid->setLinearVelocity(bt(linear));
  b->rigid->setAngularVelocity(bt(angular));
  b->rigid->activate(true);
}

BodyState World::Impl::state_of(const Body& b) const {
  BodyState s;
  s.pose = b.body_pose();
  s.linear_velocity = eig(b.rigid->getLinearVelocity());
  s.angular_velocity = eig(b.rigid->getAngularVelocity());
  return s;
}

World::Impl::Body* World::Impl::find_body(const std::string& name) const {
  for (const auto& b : bodies) {
    if (b->name == name) return b.get();
  }
  throw std::invalid_argument("no body named '" + name + "' in world '" + world.name + "'");
}

World::Impl::Body* World::Impl::find_dynamic_body(const std::string& name) const {
  Body* b = find_body(name);
  if (b->rigid->isStaticObject() || b == robot_body) {
    throw std::invalid_argument("body '" + name + "' is static or the robot: only scene bodies with mass can be moved");
  }
  return b;
}

const world_detail::JointLink& World::Impl::joint_link(const std::string& model, const std::string& joint) const {
  for (const auto& m : models) {
    if (m.instance->name != model) continue;
    const auto it = m.joints.find(joint);
    if (it == m.joints.end()) throw std::invalid_argument("model '" + model + "' has no movable joint '" + joint + "'");
    return it->second;
  }
  throw std::invalid_argument("no model named '" + model + "' in world '" + world.name + "'");
}

}  // namespace sim
