// World::Impl's construction: scene bodies, furniture models (one body per
// link group, a servoed constraint per movable joint) and the robot.
#include <algorithm>
#include <string>

#include "config/load_error.h"
#include "drivers/pose2d.h"
#include "world_impl.h"

namespace sim {

using world_detail::GroupContent;
using world_detail::LinkGroups;
using world_detail::ModelRuntime;
using world_detail::PlacedShape;

const Material* World::Impl::material_for(const std::string& name) const {
  if (const auto it = world.materials.find(name); it != world.materials.end()) return &it->second;
  if (robot) {
    if (const auto it = robot->materials.find(name); it != robot->materials.end()) return &it->second;
  }
  return &world.materials.at("default");
}

// Resting scene bodies may sleep (Bullet's deactivation is driven by
// velocity thresholds and sim time, so it is deterministic); contact with
// an active body, or a new joint target, wakes them.
World::Impl::Body* World::Impl::add_body(std::unique_ptr<Body> body) {
  dynamics->addRigidBody(body->rigid.get());
  bodies.push_back(std::move(body));
  return bodies.back().get();
}

void World::Impl::build_scene_body(const BodyModel& b) {
  std::vector<PlacedShape> shapes;
  std::vector<MassProperties> parts;
  double total_volume = 0.0;
  for (const auto& s : b.shapes) total_volume += volume(s.geometry);
  for (const auto& s : b.shapes) {
    shapes.push_back({s.pose, &s.geometry, material_for(s.material)});
    if (!b.is_static) parts.push_back(solid(s.geometry, s.pose, b.mass_kg * volume(s.geometry) / total_volume));
  }
  Body* body = add_body(world_detail::make_body(b.name, shapes, combine(parts), b.pose));
  if (!b.is_static) add_free_body(body);
}

// A scene body resting on something at the start sleeps from its first
// steps, not after Bullet's deactivation time (2 s of contact solving for
// every can on a shelf: 800 resting cans made a 10 s run 16x slower than
// none, bench/resting_cans.py). Resting: a contact within kRestGap below it
// on a surface within kLevel of horizontal, where nothing slides (tan 8 deg
// = 0.14, below any friction in the materials). Its timer is set to the
// deactivation time, so it sleeps once a step leaves it slower than
// Bullet's sleeping thresholds; a body in the air or on a slope settles as
// before. Not caught: a body placed level but beyond its balance (its
// centre of mass outside its support) stays as placed until something
// wakes it. Whatever comes near (an awake body's bounds overlapping its
// own), an event that moves it or a joint target wakes it, as it would any
// sleeping body. (Judging stillness after a few steps instead does not
// work: resting cylinders on a box still rock at up to 6 mm/s and
// 0.1 rad/s after 20 ms, as fast as a slow slide.)
void World::Impl::sleep_resting_bodies() {
  if (dormancy.free.empty()) return;
  constexpr btScalar kRestGap = btScalar(0.001);  // (m)
  const btScalar kLevel = btCos(btRadians(8));      // cosine of the largest tilt
  dynamics->performDiscreteCollisionDetection();
  std::vector<const btCollisionObject*> resting;
  btDispatcher* found = dynamics->getDispatcher();
  for (int m = 0; m < found->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = found->getManifoldByIndexInternal(m);
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& p = manifold->getContactPoint(c);
      if (p.getDistance() > kRestGap) continue;
      // The normal is on body 1, toward body 0: up when 0 rests on 1.
      if (p.m_normalWorldOnB.z() > kLevel) resting.push_back(manifold->getBody0());
      if (p.m_normalWorldOnB.z() < -kLevel) resting.push_back(manifold->getBody1());
    }
  }
  std::sort(resting.begin(), resting.end());
  for (Body* body : dormancy.free) {
    btRigidBody* rigid = body->rigid.get();
    if (std::binary_search(resting.begin(), resting.end(), rigid)) rigid->setDeactivationTime(gDeactivationTime);
  }
}

void World::Impl::build_model(const ModelInstance& m) {
  const Articulation& a = *m.articulation;
  const LinkGroups groups = world_detail::group_links(a, false);
  const auto poses = a.link_poses(m.initial_positions);
  ModelRuntime runtime;
  runtime.instance = &m;
  for (std::size_t g = 0; g < groups.root_link_of_group.size(); ++g) {
    GroupContent content = world_detail::gather_group(a, groups, static_cast<int>(g), poses,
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
    runtime.group_bodies.push_back(add_body(world_detail::make_body(name, content.shapes, content.mass,
                                                                    m.pose * poses[static_cast<std::size_t>(root_link)])));
  }
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    if (a.joints[j].type != JointType::kFixed) add_joint_constraint(m, groups, poses, j, &runtime);
  }
  models.push_back(std::move(runtime));
}

void World::Impl::add_joint_constraint(const ModelInstance& m, const LinkGroups& groups,
                                       const std::vector<Eigen::Isometry3d>& poses, std::size_t j,
                                       ModelRuntime* runtime) {
  const Joint& joint = m.articulation->joints[j];
  Body* parent = runtime->group_bodies[static_cast<std::size_t>(groups.group_of_link[static_cast<std::size_t>(joint.parent)])];
  Body* child = runtime->group_bodies[static_cast<std::size_t>(groups.group_of_link[static_cast<std::size_t>(joint.child)])];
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
  runtime->joints[joint.name] = {c.get(), &joint, motor};
  constraints.push_back(std::move(c));
}

void World::Impl::build_robot() {
  const Articulation& a = *robot->articulation;
  robot_joints.assign(a.joints.size(), 0.0);
  const LinkGroups groups = world_detail::group_links(a, true);
  const auto poses = a.link_poses(robot_joints);
  GroupContent content =
      world_detail::gather_group(a, groups, 0, poses, [this](const std::string& n) { return material_for(n); });
  if (content.mass.mass_kg <= 0.0) {
    throw config::LoadError(a.source.string(), a.links[0].line, "robot", "the robot needs links with mass > 0");
  }
  Eigen::Isometry3d pose = drivers::to_isometry(start.pose);
  const int left_link = a.joints[static_cast<std::size_t>(robot->left_wheel)].child;
  const int right_link = a.joints[static_cast<std::size_t>(robot->right_wheel)].child;
  for (std::size_t i = 0; i < content.shapes.size(); ++i) {
    if (content.shapes[i].link == left_link || content.shapes[i].link == right_link) wheel_children.push_back(static_cast<int>(i));
  }
  if (wheel_children.empty()) {
    throw config::LoadError(a.source.string(), 0, "drive", "the drive wheels need collision shapes (they carry the robot)");
  }
  // Rest the lowest point of the robot 1 mm above the floor.
  pose.translation().z() = start.floor_z_m - world_detail::lowest_point(content.shapes) + 0.001;
  robot_body = add_body(world_detail::make_body(robot->name, content.shapes, content.mass, pose));
  robot_body->rigid->setActivationState(DISABLE_DEACTIVATION);  // the drive acts every step
  // The drive sets the planar velocity every step, as the base's motor
  // controllers do; ground friction on top of that would only bleed speed.
  // Contacts still carry the weight and push what the robot meets.
  robot_body->rigid->setFriction(0.0f);
}

}  // namespace sim
