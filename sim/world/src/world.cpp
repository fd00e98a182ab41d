#include "sim/world.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstring>
#include <map>
#include <algorithm>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "config/load_error.h"
#include "sim/state_hasher.h"

namespace sim {
namespace {

// Collision margins. Bullet keeps a box's, cylinder's or sphere's margin
// inside its true surface, so a few millimetres cost no accuracy and make
// GJK contacts steady (0.2 mm made the wheels jolt the base by a degree); a
// convex hull's margin grows it outward, so hulls keep theirs small.
constexpr btScalar kPrimitiveMargin = 0.004f;  // m
constexpr btScalar kHullMargin = 0.0005f;      // m

btVector3 bt(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}
btTransform bt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     bt(t.translation()));
}
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = eig(t.getOrigin());
  return out;
}

// Only x, y, z: a btVector3's fourth float is padding with no defined value.
void add_vector(const btVector3& v, StateHasher* h) {
  h->add(v.x());
  h->add(v.y());
  h->add(v.z());
}

double yaw_of(const Eigen::Matrix3d& r) { return std::atan2(r(1, 0), r(0, 0)); }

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

std::unique_ptr<btCollisionShape> make_child(const Geometry& geometry, bool dynamic, Body* body) {
  std::unique_ptr<btCollisionShape> shape;
  if (const auto* b = std::get_if<Box>(&geometry)) {
    shape = std::make_unique<btBoxShape>(bt(b->size / 2.0));
  } else if (const auto* c = std::get_if<Cylinder>(&geometry)) {
    shape = std::make_unique<btCylinderShapeZ>(bt(Eigen::Vector3d(c->radius, c->radius, c->length / 2.0)));
  } else if (const auto* s = std::get_if<Sphere>(&geometry)) {
    shape = std::make_unique<btSphereShape>(static_cast<btScalar>(s->radius));
  } else {
    const auto& m = std::get<Mesh>(geometry);
    const Eigen::Vector3f scale = m.scale.cast<float>();
    if (dynamic) {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : m.mesh->vertices) hull->addPoint(btVector3(v.x() * scale.x(), v.y() * scale.y(), v.z() * scale.z()), false);
      hull->recalcLocalAabb();
      shape = std::move(hull);
    } else {
      auto tri = std::make_unique<btTriangleMesh>();
      const auto vertex = [&](std::uint32_t i) {
        const Eigen::Vector3f& v = m.mesh->vertices[i];
        return btVector3(v.x() * scale.x(), v.y() * scale.y(), v.z() * scale.z());
      };
      for (const auto& t : m.mesh->triangles) tri->addTriangle(vertex(t[0]), vertex(t[1]), vertex(t[2]));
      shape = std::make_unique<btBvhTriangleMeshShape>(tri.get(), true);
      body->triangles.push_back(std::move(tri));
    }
  }
  shape->setMargin(std::holds_alternative<Mesh>(geometry) ? kHullMargin : kPrimitiveMargin);
  return shape;
}

// Builds a body at `pose` (body frame in world). Static when mass is zero.
std::unique_ptr<Body> make_body(std::string name, const std::vector<PlacedShape>& shapes, const MassProperties& mass,
                                const Eigen::Isometry3d& pose) {
  auto body = std::make_unique<Body>();
  body->name = std::move(name);
  body->shapes = shapes;
  const bool dynamic = mass.mass_kg > 0.0;
  PrincipalFrame principal_frame;
  if (dynamic) {
    principal_frame = principal(mass);
    body->com_in_body = principal_frame.frame;
  }
  body->compound = std::make_unique<btCompoundShape>(true, static_cast<int>(shapes.size()));
  for (const auto& s : shapes) {
    auto child = make_child(*s.geometry, dynamic, body.get());
    body->compound->addChildShape(bt(body->com_in_body.inverse() * s.pose), child.get());
    body->children.push_back(std::move(child));
  }
  const btVector3 inertia = bt(principal_frame.moments.cwiseMax(1e-9));
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(dynamic ? mass.mass_kg : 0.0), nullptr,
                                                body->compound.get(), dynamic ? inertia : btVector3(0, 0, 0));
  info.m_startWorldTransform = bt(pose * body->com_in_body);
  const Material* material = shapes.empty() ? nullptr : shapes.front().material;
  if (material != nullptr) {
    // Bullet keeps one friction per body: the first shape's material governs it.
    info.m_friction = static_cast<btScalar>(material->friction);
    info.m_restitution = static_cast<btScalar>(material->restitution);
  }
  body->rigid = std::make_unique<btRigidBody>(info);
  return body;
}

// Exact lowest z of the shapes (Bullet's compound AABB is conservative once
// the principal axes rotate the children).
double lowest_point(const std::vector<PlacedShape>& shapes) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& s : shapes) {
    const Eigen::Matrix3d r = s.pose.linear();
    const double cz = s.pose.translation().z();
    double z = cz;
    if (const auto* b = std::get_if<Box>(s.geometry)) {
      z = cz - r.row(2).cwiseAbs().dot(b->size / 2.0);
    } else if (const auto* c = std::get_if<Cylinder>(s.geometry)) {
      const double az = std::fabs(r(2, 2));
      z = cz - az * c->length / 2.0 - c->radius * std::sqrt(std::max(0.0, 1.0 - az * az));
    } else if (const auto* sp = std::get_if<Sphere>(s.geometry)) {
      z = cz - sp->radius;
    } else {
      const auto& m = std::get<Mesh>(*s.geometry);
      for (const auto& v : m.mesh->vertices) z = std::min(z, (s.pose * v.cast<double>().cwiseProduct(m.scale)).z());
    }
    lowest = std::min(lowest, z);
  }
  return std::isfinite(lowest) ? lowest : 0.0;
}

// Links of an articulation partitioned into groups that move as one.
struct LinkGroups {
  std::vector<int> group_of_link;          // group index per link
  std::vector<int> root_link_of_group;     // first (closest to root) link per group
};

LinkGroups group_links(const Articulation& a, bool merge_all) {
  LinkGroups g;
  g.group_of_link.assign(a.links.size(), -1);
  g.group_of_link[0] = 0;
  g.root_link_of_group.push_back(0);
  for (const auto& j : a.joints) {  // parents come first
    const auto child = static_cast<std::size_t>(j.child);
    if (merge_all || j.type == JointType::kFixed) {
      g.group_of_link[child] = g.group_of_link[static_cast<std::size_t>(j.parent)];
    } else {
      g.group_of_link[child] = static_cast<int>(g.root_link_of_group.size());
      g.root_link_of_group.push_back(j.child);
    }
  }
  return g;
}

struct GroupContent {
  std::vector<PlacedShape> shapes;
  MassProperties mass;
};

// Shapes and mass of one group, in the frame of the group's root link.
GroupContent gather_group(const Articulation& a, const LinkGroups& groups, int group,
                          const std::vector<Eigen::Isometry3d>& link_poses,
                          const std::function<const Material*(const std::string&)>& material_for) {
  GroupContent out;
  const Eigen::Isometry3d root_inv = link_poses[static_cast<std::size_t>(groups.root_link_of_group[static_cast<std::size_t>(group)])].inverse();
  std::vector<MassProperties> parts;
  for (std::size_t l = 0; l < a.links.size(); ++l) {
    if (groups.group_of_link[l] != group) continue;
    const Link& link = a.links[l];
    const Eigen::Isometry3d in_group = root_inv * link_poses[l];
    for (const auto& c : link.collisions) out.shapes.push_back({in_group * c.pose, &c.geometry, material_for(c.material), static_cast<int>(l)});
    if (link.inertial.mass_kg > 0.0) parts.push_back(transformed(link.inertial, in_group));
  }
  out.mass = combine(parts);
  return out;
}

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

}  // namespace

struct World::Impl {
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
  std::vector<std::unique_ptr<btGeneric6DofSpring2Constraint>> constraints;
  std::vector<ModelRuntime> models;
  std::map<std::string, Material> robot_materials;

  // Robot state.
  Body* robot_body = nullptr;
  std::vector<int> wheel_children;  // compound child indices of the drive wheels' shapes
  RobotPlacement start;
  drivers::VelocityCommand command;
  double linear_mps = 0.0;   // what the base currently tracks (m/s)
  double angular_radps = 0.0;  // (rad/s)
  std::vector<double> robot_joints;  // per URDF joint (rad or m)

  Impl(const WorldModel& w, const RobotModel* r, const WorldOptions& o) : world(w), robot(r), options(o) {}

  ~Impl() {
    if (dynamics) {
      for (auto& c : constraints) dynamics->removeConstraint(c.get());
      for (auto& b : bodies) dynamics->removeRigidBody(b->rigid.get());
    }
  }

  const Material* material_for(const std::string& name) const {
    if (const auto it = world.materials.find(name); it != world.materials.end()) return &it->second;
    if (robot) {
      if (const auto it = robot->materials.find(name); it != robot->materials.end()) return &it->second;
    }
    return &world.materials.at("default");
  }

  // Resting scene bodies may sleep (Bullet's deactivation is driven by
  // velocity thresholds and sim time, so it is deterministic); contact with
  // an active body, or a new joint target, wakes them.
  Body* add_body(std::unique_ptr<Body> body) {
    dynamics->addRigidBody(body->rigid.get());
    bodies.push_back(std::move(body));
    return bodies.back().get();
  }

  void build_scene_body(const BodyModel& b) {
    std::vector<PlacedShape> shapes;
    std::vector<MassProperties> parts;
    double total_volume = 0.0;
    for (const auto& s : b.shapes) total_volume += volume(s.geometry);
    for (const auto& s : b.shapes) {
      shapes.push_back({s.pose, &s.geometry, material_for(s.material)});
      if (!b.is_static) parts.push_back(solid(s.geometry, s.pose, b.mass_kg * volume(s.geometry) / total_volume));
    }
    add_body(make_body(b.name, shapes, combine(parts), b.pose));
  }

  void build_model(const ModelInstance& m) {
    const Articulation& a = *m.articulation;
    const LinkGroups groups = group_links(a, false);
    const auto poses = a.link_poses(m.initial_positions);
    ModelRuntime runtime;
    runtime.instance = &m;
    for (std::size_t g = 0; g < groups.root_link_of_group.size(); ++g) {
      GroupContent content = gather_group(a, groups, static_cast<int>(g), poses,
                                          [this](const std::string& n) { return material_for(n); });
      const int root_link = groups.root_link_of_group[g];
      const bool is_static = g == 0 && m.fixed;
      if (!is_static && content.mass.mass_kg <= 0.0) {
        throw config::LoadError(a.source.string(), a.links[static_cast<std::size_t>(root_link)].line,
                        "link '" + a.links[static_cast<std::size_t>(root_link)].name + "'",
                        "a moving part needs an <inertial> with mass > 0");
      }
      if (is_static) content.mass = MassProperties{};
      const std::string name = m.name + "/" + a.links[static_cast<std::size_t>(root_link)].name;
      runtime.group_bodies.push_back(add_body(make_body(name, content.shapes, content.mass,
                                                        m.pose * poses[static_cast<std::size_t>(root_link)])));
    }
    for (std::size_t j = 0; j < a.joints.size(); ++j) {
      const Joint& joint = a.joints[j];
      if (joint.type == JointType::kFixed) continue;
      Body* parent = runtime.group_bodies[static_cast<std::size_t>(groups.group_of_link[static_cast<std::size_t>(joint.parent)])];
      Body* child = runtime.group_bodies[static_cast<std::size_t>(groups.group_of_link[static_cast<std::size_t>(joint.child)])];
      // Joint frame with x along the axis; the constraint measures q as the
      // child's offset from the zero position along (or about) that x.
      Eigen::Isometry3d align = Eigen::Isometry3d::Identity();
      align.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), joint.axis).toRotationMatrix();
      const Eigen::Isometry3d parent_link_world = m.pose * poses[static_cast<std::size_t>(joint.parent)];
      const Eigen::Isometry3d child_link_world = m.pose * poses[static_cast<std::size_t>(joint.child)];
      const Eigen::Isometry3d in_parent = eig(parent->rigid->getWorldTransform()).inverse() * parent_link_world * joint.origin * align;
      const Eigen::Isometry3d in_child = eig(child->rigid->getWorldTransform()).inverse() * child_link_world * align;
      auto c = std::make_unique<btGeneric6DofSpring2Constraint>(*parent->rigid, *child->rigid, bt(in_parent), bt(in_child));
      const bool prismatic = joint.type == JointType::kPrismatic;
      const auto lo = static_cast<btScalar>(joint.lower), hi = static_cast<btScalar>(joint.upper);
      c->setLinearLowerLimit(btVector3(prismatic ? lo : 0, 0, 0));
      c->setLinearUpperLimit(btVector3(prismatic ? hi : 0, 0, 0));
      if (joint.type == JointType::kContinuous) {
        c->setAngularLowerLimit(btVector3(1, 0, 0));  // lower > upper frees the axis
        c->setAngularUpperLimit(btVector3(-1, 0, 0));
      } else {
        c->setAngularLowerLimit(btVector3(prismatic ? 0 : lo, 0, 0));
        c->setAngularUpperLimit(btVector3(prismatic ? 0 : hi, 0, 0));
      }
      const int motor = prismatic ? 0 : 3;
      c->enableMotor(motor, true);
      c->setServo(motor, true);
      c->setServoTarget(motor, static_cast<btScalar>(m.initial_positions[j]));
      c->setTargetVelocity(motor, static_cast<btScalar>(joint.velocity > 0 ? joint.velocity : 0.5));
      c->setMaxMotorForce(motor, static_cast<btScalar>(joint.effort > 0 ? joint.effort : 100.0));
      dynamics->addConstraint(c.get(), true);
      runtime.joints[joint.name] = {c.get(), &joint, motor};
      constraints.push_back(std::move(c));
    }
    models.push_back(std::move(runtime));
  }

  void build_robot() {
    const Articulation& a = *robot->articulation;
    robot_joints.assign(a.joints.size(), 0.0);
    const LinkGroups groups = group_links(a, true);
    const auto poses = a.link_poses(robot_joints);
    GroupContent content =
        gather_group(a, groups, 0, poses, [this](const std::string& n) { return material_for(n); });
    if (content.mass.mass_kg <= 0.0) {
      throw config::LoadError(a.source.string(), a.links[0].line, "robot", "the robot needs links with mass > 0");
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(start.pose.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(start.pose.x_m, start.pose.y_m, 0.0);
    const int left_link = a.joints[static_cast<std::size_t>(robot->left_wheel)].child;
    const int right_link = a.joints[static_cast<std::size_t>(robot->right_wheel)].child;
    for (std::size_t i = 0; i < content.shapes.size(); ++i) {
      if (content.shapes[i].link == left_link || content.shapes[i].link == right_link) wheel_children.push_back(static_cast<int>(i));
    }
    if (wheel_children.empty()) {
      throw config::LoadError(a.source.string(), 0, "drive", "the drive wheels need collision shapes (they carry the robot)");
    }
    // Rest the lowest point of the robot 1 mm above the floor.
    pose.translation().z() = start.floor_z_m - lowest_point(content.shapes) + 0.001;
    robot_body = add_body(make_body(robot->name, content.shapes, content.mass, pose));
    robot_body->rigid->setActivationState(DISABLE_DEACTIVATION);  // the drive acts every step
    // The drive sets the planar velocity every step, as the base's motor
    // controllers do; ground friction on top of that would only bleed speed.
    // Contacts still carry the weight and push what the robot meets.
    robot_body->rigid->setFriction(0.0f);
  }

  // True while a drive wheel touches something below it: only then can the
  // wheels push the base.
  bool supported() const {
    const btRigidBody* rb = robot_body->rigid.get();
    const auto is_wheel = [this](int child) {
      return std::find(wheel_children.begin(), wheel_children.end(), child) != wheel_children.end();
    };
    const int n = dispatcher->getNumManifolds();
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
      const bool is0 = m->getBody0() == rb;
      if (!is0 && m->getBody1() != rb) continue;
      for (int p = 0; p < m->getNumContacts(); ++p) {
        const btManifoldPoint& pt = m->getContactPoint(p);
        if (pt.getDistance() > 0.005f || !is_wheel(is0 ? pt.m_index0 : pt.m_index1)) continue;
        // The normal points from body 1 toward body 0.
        const btScalar up = is0 ? pt.m_normalWorldOnB.z() : -pt.m_normalWorldOnB.z();
        if (up > 0.7f) return true;
      }
    }
    return false;
  }

  void drive(double dt) {
    const DriveModel& d = robot->drive;
    const auto ramp = [dt](double current, double target, double limit, double accel) {
      target = std::clamp(target, -limit, limit);
      const double max_change = accel * dt;
      return current + std::clamp(target - current, -max_change, max_change);
    };
    linear_mps = ramp(linear_mps, command.linear_mps, d.max_linear_mps, d.max_linear_accel_mps2);
    angular_radps = ramp(angular_radps, command.angular_radps, d.max_angular_radps, d.max_angular_accel_radps2);
    if (!supported()) return;  // wheels in the air push nothing
    btRigidBody& rb = *robot_body->rigid;
    const Eigen::Matrix3d r = robot_body->body_pose().linear();
    Eigen::Vector3d heading(r(0, 0), r(1, 0), 0.0);
    if (heading.norm() < 1e-6) return;
    heading.normalize();
    const Eigen::Vector3d v = eig(rb.getLinearVelocity());
    // A differential drive turns about the axle midpoint (base_link), not
    // about the centre of mass: v_com = v_base + w x (com - base).
    const Eigen::Vector3d lever = r * robot_body->com_in_body.translation();
    const Eigen::Vector3d planar = heading * linear_mps + Eigen::Vector3d(-angular_radps * lever.y(), angular_radps * lever.x(), 0.0);
    rb.setLinearVelocity(bt(Eigen::Vector3d(planar.x(), planar.y(), v.z())));
    const Eigen::Vector3d w = eig(rb.getAngularVelocity());
    rb.setAngularVelocity(bt(Eigen::Vector3d(w.x(), w.y(), angular_radps)));
  }

  void update_wheels(double dt) {
    const BodyState s = robot_state();
    const double v = (s.pose.linear().transpose() * s.linear_velocity).x();
    const double w = s.angular_velocity.z();
    const DriveModel& d = robot->drive;
    robot_joints[static_cast<std::size_t>(robot->left_wheel)] += (v - w * d.wheel_separation_m / 2) / d.wheel_radius_m * dt;
    robot_joints[static_cast<std::size_t>(robot->right_wheel)] += (v + w * d.wheel_separation_m / 2) / d.wheel_radius_m * dt;
  }

  BodyState state_of(const Body& b) const {
    BodyState s;
    s.pose = b.body_pose();
    s.linear_velocity = eig(b.rigid->getLinearVelocity());
    s.angular_velocity = eig(b.rigid->getAngularVelocity());
    return s;
  }
  BodyState robot_state() const { return state_of(*robot_body); }

  Body* find_body(const std::string& name) const {
    for (const auto& b : bodies) {
      if (b->name == name) return b.get();
    }
    throw std::invalid_argument("no body named '" + name + "' in world '" + world.name + "'");
  }
  Body* find_dynamic_body(const std::string& name) const {
    Body* b = find_body(name);
    if (b->rigid->isStaticObject() || b == robot_body) {
      throw std::invalid_argument("body '" + name + "' is static or the robot: only scene bodies with mass can be moved");
    }
    return b;
  }

  const JointLink& joint_link(const std::string& model, const std::string& joint) const {
    for (const auto& m : models) {
      if (m.instance->name != model) continue;
      const auto it = m.joints.find(joint);
      if (it == m.joints.end()) throw std::invalid_argument("model '" + model + "' has no movable joint '" + joint + "'");
      return it->second;
    }
    throw std::invalid_argument("no model named '" + model + "' in world '" + world.name + "'");
  }
};

World::World(const WorldModel& world, const RobotModel* robot, const RobotPlacement& start,
             const WorldOptions& options)
    : impl_(std::make_unique<Impl>(world, robot, options)) {
  if (options.step_ns <= 0) throw std::invalid_argument("World: step_ns must be positive");
  Impl& s = *impl_;
  s.start = start;
  s.config = std::make_unique<btDefaultCollisionConfiguration>();
  s.dispatcher = std::make_unique<btCollisionDispatcher>(s.config.get());
  s.broadphase = std::make_unique<btDbvtBroadphase>();
  s.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  s.dynamics = std::make_unique<btDiscreteDynamicsWorld>(s.dispatcher.get(), s.broadphase.get(), s.solver.get(), s.config.get());
  s.dynamics->setGravity(bt(world.gravity));
  for (const auto& b : world.bodies) s.build_scene_body(b);
  for (const auto& m : world.models) s.build_model(m);
  if (robot != nullptr) s.build_robot();
}

World::~World() = default;

void World::step() {
  Impl& s = *impl_;
  const double dt = drivers::ns_to_seconds(s.options.step_ns);
  if (s.robot_body) s.drive(dt);
  // maxSubSteps = 0: exactly one internal step of dt, no interpolation.
  s.dynamics->stepSimulation(static_cast<btScalar>(dt), 0, static_cast<btScalar>(dt));
  if (s.robot_body) s.update_wheels(dt);
  ++s.steps;
  s.time_ns = s.steps * s.options.step_ns;
}

drivers::TimeNs World::time_ns() const { return impl_->time_ns; }
drivers::TimeNs World::step_ns() const { return impl_->options.step_ns; }
std::int64_t World::steps() const { return impl_->steps; }

void World::set_velocity_command(const drivers::VelocityCommand& command) {
  if (!std::isfinite(command.linear_mps) || !std::isfinite(command.angular_radps)) {
    throw std::invalid_argument("velocity command must be finite");
  }
  impl_->command = command;
}

void World::set_joint_target(const std::string& model, const std::string& joint, double position) {
  const JointLink& link = impl_->joint_link(model, joint);
  if (!std::isfinite(position)) throw std::invalid_argument("joint target must be finite");
  if (link.joint->type != JointType::kContinuous) position = std::clamp(position, link.joint->lower, link.joint->upper);
  link.constraint->setServoTarget(link.motor_index, static_cast<btScalar>(position));
  link.constraint->getRigidBodyA().activate(true);
  link.constraint->getRigidBodyB().activate(true);
}

double World::joint_position(const std::string& model, const std::string& joint) const {
  const JointLink& link = impl_->joint_link(model, joint);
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

std::vector<std::string> World::body_names() const {
  std::vector<std::string> out;
  for (const auto& b : impl_->bodies) out.push_back(b->name);
  return out;
}

BodyState World::body_state(const std::string& name) const {
  for (const auto& b : impl_->bodies) {
    if (b->name == name) return impl_->state_of(*b);
  }
  throw std::invalid_argument("no body named '" + name + "'");
}

std::vector<PlacedGeometry> World::shapes() const {
  std::vector<PlacedGeometry> out;
  for (const auto& b : impl_->bodies) {
    const Eigen::Isometry3d pose = b->body_pose();
    for (const auto& s : b->shapes) out.push_back({b->name, pose * s.pose, s.geometry, s.material});
  }
  return out;
}

std::vector<BodyView> World::bodies() const {
  std::vector<BodyView> out;
  for (const auto& b : impl_->bodies) {
    BodyView view{b->name, b->rigid->isStaticObject(), b->body_pose(), {}};
    for (const auto& s : b->shapes) view.shapes.push_back({b->name, s.pose, s.geometry, s.material});
    out.push_back(std::move(view));
  }
  return out;
}

std::vector<Eigen::Isometry3d> World::body_poses() const {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(impl_->bodies.size());
  for (const auto& b : impl_->bodies) out.push_back(b->body_pose());
  return out;
}

BulletRayHit World::bullet_ray_test(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range_m,
                                    bool include_robot) const {
  // Closest hit, optionally ignoring the robot that carries the sensor.
  struct Callback : btCollisionWorld::ClosestRayResultCallback {
    Callback(const btVector3& from, const btVector3& to, const btCollisionObject* skip)
        : ClosestRayResultCallback(from, to), skip_(skip) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      return proxy->m_clientObject != skip_ && ClosestRayResultCallback::needsCollision(proxy);
    }
    const btCollisionObject* skip_;
  };
  const btVector3 from = bt(origin), to = bt(origin + direction * max_range_m);
  const btCollisionObject* skip = include_robot || !impl_->robot_body ? nullptr : impl_->robot_body->rigid.get();
  Callback cb(from, to, skip);
  impl_->dynamics->rayTest(from, to, cb);
  BulletRayHit out;
  if (!cb.hasHit()) return out;
  out.hit = true;
  out.range_m = static_cast<double>(cb.m_closestHitFraction) * max_range_m;
  out.normal = eig(cb.m_hitNormalWorld).normalized();
  for (const auto& b : impl_->bodies) {
    if (b->rigid.get() == cb.m_collisionObject) out.body = b->name;
  }
  return out;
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

drivers::Odometry World::odometry() const {
  const BodyState s = robot_state();
  const Impl& i = *impl_;
  drivers::Odometry odom;
  odom.stamp_ns = i.time_ns;
  // The odom frame is the start pose, as on a robot whose odometry is reset at boot.
  const double c = std::cos(i.start.pose.yaw_rad), sn = std::sin(i.start.pose.yaw_rad);
  const double dx = s.pose.translation().x() - i.start.pose.x_m, dy = s.pose.translation().y() - i.start.pose.y_m;
  odom.pose.x_m = c * dx + sn * dy;
  odom.pose.y_m = -sn * dx + c * dy;
  odom.pose.yaw_rad = std::remainder(yaw_of(s.pose.linear()) - i.start.pose.yaw_rad, 2 * std::numbers::pi);
  odom.linear_mps = (s.pose.linear().transpose() * s.linear_velocity).x();
  odom.angular_radps = s.angular_velocity.z();
  return odom;
}

double World::robot_joint_position(const std::string& joint) const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  const int j = impl_->robot->articulation->joint_index(joint);
  if (j < 0) throw std::invalid_argument("robot has no joint '" + joint + "'");
  return impl_->robot_joints[static_cast<std::size_t>(j)];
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

std::vector<std::string> World::robot_contacts() const {
  if (!has_robot()) return {};
  const btRigidBody* robot = impl_->robot_body->rigid.get();
  std::vector<const btCollisionObject*> touching;
  const int n = impl_->dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = impl_->dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* other = m->getBody0() == robot ? m->getBody1() : m->getBody1() == robot ? m->getBody0() : nullptr;
    if (other == nullptr) continue;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      if (m->getContactPoint(p).getDistance() <= 0.001f) {
        touching.push_back(other);
        break;
      }
    }
  }
  std::vector<std::string> out;
  for (const auto& b : impl_->bodies) {
    if (std::find(touching.begin(), touching.end(), b->rigid.get()) != touching.end()) out.push_back(b->name);
  }
  return out;
}

bool World::robot_supported() const { return has_robot() && impl_->supported(); }

void World::set_body_pose(const std::string& name, const Eigen::Isometry3d& pose) {
  Body* b = impl_->find_dynamic_body(name);
  b->rigid->setWorldTransform(bt(pose * b->com_in_body));
  b->rigid->setInterpolationWorldTransform(b->rigid->getWorldTransform());
  b->rigid->setLinearVelocity(btVector3(0, 0, 0));
  b->rigid->setAngularVelocity(btVector3(0, 0, 0));
  b->rigid->activate(true);
}

void World::set_body_velocity(const std::string& name, const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  Body* b = impl_->find_dynamic_body(name);
  b->rigid->setLinearVelocity(bt(linear));
  b->rigid->setAngularVelocity(bt(angular));
  b->rigid->activate(true);
}

Eigen::AlignedBox3d World::body_bounds(const std::string& name) const {
  const Body* b = impl_->find_body(name);
  btVector3 lo, hi;
  b->rigid->getCollisionShape()->getAabb(b->rigid->getWorldTransform(), lo, hi);
  return {eig(lo), eig(hi)};
}

namespace {

// GJK distance of two convex shapes (m, negative when they overlap).
double convex_distance(const btConvexShape* a, const btTransform& ta, const btConvexShape* b, const btTransform& tb) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver penetration;
  btGjkPairDetector gjk(a, b, &simplex, &penetration);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);
  return out.m_hasResult ? static_cast<double>(out.m_distance) : 0.0;
}

}  // namespace

double World::robot_clearance(const std::string& body) const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  const Body* other = impl_->find_body(body);
  const btCompoundShape& ra = *impl_->robot_body->compound;
  const btCompoundShape& ob = *other->compound;
  const btTransform& wa = impl_->robot_body->rigid->getWorldTransform();
  const btTransform& wb = other->rigid->getWorldTransform();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < ra.getNumChildShapes(); ++i) {
    const auto* ca = dynamic_cast<const btConvexShape*>(ra.getChildShape(i));
    if (ca == nullptr) continue;  // the robot's shapes are primitives and hulls
    const btTransform ta = wa * ra.getChildTransform(i);
    for (int j = 0; j < ob.getNumChildShapes(); ++j) {
      const btTransform tb = wb * ob.getChildTransform(j);
      if (const auto* cb = dynamic_cast<const btConvexShape*>(ob.getChildShape(j))) {
        best = std::min(best, convex_distance(ca, ta, cb, tb));
      } else {
        // A static triangle mesh: its bounding box stands in (a lower bound).
        btVector3 lo, hi;
        ob.getChildShape(j)->getAabb(tb, lo, hi);
        const btBoxShape box((hi - lo) / 2);
        btTransform centre = btTransform::getIdentity();
        centre.setOrigin((lo + hi) / 2);
        best = std::min(best, convex_distance(ca, ta, &box, centre));
      }
    }
  }
  return std::max(0.0, best);
}

std::array<Eigen::Vector2d, 4> World::robot_footprint() const {
  if (!has_robot()) throw std::logic_error("World has no robot");
  Eigen::AlignedBox3d box;
  for (const auto& s : impl_->robot_body->shapes) {
    const Eigen::Vector3d h = half_extents(*s.geometry);
    for (int c = 0; c < 8; ++c) {
      box.extend(s.pose * Eigen::Vector3d((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z()));
    }
  }
  const Eigen::Isometry3d pose = robot_state().pose;
  const auto corner = [&](double x, double y) {
    const Eigen::Vector3d p = pose * Eigen::Vector3d(x, y, 0.0);
    return Eigen::Vector2d(p.x(), p.y());
  };
  return {corner(box.max().x(), box.max().y()), corner(box.min().x(), box.max().y()), corner(box.min().x(), box.min().y()),
          corner(box.max().x(), box.min().y())};
}

std::vector<PlacedVisual> World::visuals() const {
  const Impl& s = *impl_;
  // URDF links each furniture or robot body carries, in the body frame.
  std::map<const Body*, std::vector<std::pair<const Link*, Eigen::Isometry3d>>> links;
  for (const auto& m : s.models) {
    const Articulation& a = *m.instance->articulation;
    const LinkGroups groups = group_links(a, false);
    const auto poses = a.link_poses(m.instance->initial_positions);
    for (std::size_t l = 0; l < a.links.size(); ++l) {
      const auto g = static_cast<std::size_t>(groups.group_of_link[l]);
      const auto root = static_cast<std::size_t>(groups.root_link_of_group[g]);
      links[m.group_bodies[g]].emplace_back(&a.links[l], poses[root].inverse() * poses[l]);
    }
  }
  if (s.robot_body != nullptr) {
    // The robot is one body, but its wheels and laser turn: pose its links
    // with the current joint state.
    const Articulation& a = *s.robot->articulation;
    const auto poses = a.link_poses(s.robot_joints);
    for (std::size_t l = 0; l < a.links.size(); ++l) links[s.robot_body].emplace_back(&a.links[l], poses[l]);
  }
  std::vector<PlacedVisual> out;
  for (const auto& b : s.bodies) {
    const Eigen::Isometry3d pose = b->body_pose();
    if (const auto it = links.find(b.get()); it != links.end()) {
      for (const auto& [link, in_body] : it->second) {
        for (const auto& v : link->visuals) out.push_back({b->name, pose * in_body * v.pose, &v.geometry, v.rgba});
      }
      continue;
    }
    for (const auto& shape : b->shapes) {
      out.push_back({b->name, pose * shape.pose, shape.geometry, shape.material != nullptr ? shape.material->rgba : Material{}.rgba});
    }
  }
  return out;
}

}  // namespace sim
