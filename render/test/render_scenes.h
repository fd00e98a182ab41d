#pragma once
// Worlds the render tests draw, built in code (like sim/test/sensor_scenes.h)
// or loaded from worlds/.
#include <memory>

#include "testing/sensor_scenes.h"
#include "sim/world.h"
#include "sim/world_model.h"

namespace render::test {

// Models and the World built from them, kept together: the World points into
// the models, so they live on the heap and a moved Scene keeps them in place.
struct Scene {
  std::unique_ptr<sim::WorldModel> world;
  std::unique_ptr<sim::RobotModel> robot;
  std::unique_ptr<sim::World> sim_world;
  const sim::World& w() const { return *sim_world; }
};

inline sim::WorldModel kitchen() {
  return sim::load_world(sim::test::source_dir() / "worlds/kitchen.yaml", sim::test::repo_resolver());
}

// Builds the World; with a robot at `start` when `with_robot`.
inline Scene make_scene(sim::WorldModel world, bool with_robot, const drivers::Pose2D& start = {}) {
  Scene s;
  s.world = std::make_unique<sim::WorldModel>(std::move(world));
  if (with_robot) s.robot = std::make_unique<sim::RobotModel>(sim::test::pioneer());
  s.sim_world = std::make_unique<sim::World>(*s.world, s.robot.get(), sim::RobotPlacement{start, 0.0});
  return s;
}

inline void add_sphere(sim::WorldModel* w, const std::string& name, const Eigen::Vector3d& centre, double radius,
                       const std::string& material) {
  sim::BodyModel b;
  b.name = name;
  b.pose.translation() = centre;
  b.shapes.push_back({Eigen::Isometry3d::Identity(), sim::Sphere{radius}, material});
  w->bodies.push_back(b);
}

}  // namespace render::test
