#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <set>

#include "sim/articulation.h"
#include "sim/robot_model.h"
#include "testing/test_paths.h"

namespace sim {
namespace {

namespace fs = std::filesystem;

TEST(UrdfLoader, PioneerHasItsLinksJointsAndMeshesInThreeFormats) {
  const auto a = load_urdf(test::source_dir() / "robots/pioneer3dx/urdf/pioneer3dx.urdf", test::repo_resolver());
  EXPECT_EQ(a->name, "pioneer3dx");
  EXPECT_EQ(a->links.size(), 10u);
  EXPECT_EQ(a->links[0].name, "base_link");
  EXPECT_EQ(a->joints.size(), 9u);
  std::set<std::string> formats;
  for (const auto& l : a->links) {
    for (const auto& v : l.visuals) {
      if (const auto* m = std::get_if<Mesh>(&v.geometry)) formats.insert(m->mesh->source.extension().string());
    }
  }
  EXPECT_EQ(formats, (std::set<std::string>{".dae", ".obj", ".stl"}));
  EXPECT_EQ(a->meshes_loaded, 3u);  // chassis.stl serves visual and collision: loaded once
  const Joint& tilt = a->joints[static_cast<std::size_t>(a->joint_index("laser_tilt_joint"))];
  EXPECT_EQ(tilt.type, JointType::kRevolute);
  EXPECT_NEAR(tilt.upper, 1.0472, 1e-9);
  EXPECT_EQ(a->joints[static_cast<std::size_t>(a->joint_index("left_wheel_joint"))].type, JointType::kContinuous);
}

const TriangleMesh* first_mesh(const Articulation& a) {
  for (const auto& l : a.links) {
    for (const auto& v : l.visuals) {
      if (const auto* m = std::get_if<Mesh>(&v.geometry)) return m->mesh.get();
    }
  }
  return nullptr;
}

// A sweep's runs share one cache (issue 14): the second load parses no mesh
// again, and a file changed since is read anew.
TEST(UrdfLoader, ResolversSharingAMeshCacheLoadEachMeshOnce) {
  PackageResolver resolver = test::repo_resolver();
  const auto cache = std::make_shared<MeshCache>();
  resolver.set_mesh_cache(cache);
  const fs::path urdf = test::source_dir() / "robots/pioneer3dx/urdf/pioneer3dx.urdf";
  const auto a = load_urdf(urdf, resolver);
  const auto b = load_urdf(urdf, resolver);
  EXPECT_EQ(cache->size(), 3u);
  ASSERT_NE(first_mesh(*a), nullptr);
  EXPECT_EQ(first_mesh(*a), first_mesh(*b));  // the same mesh, not a copy
  const auto uncached = load_urdf(urdf, test::repo_resolver());
  EXPECT_NE(first_mesh(*a), first_mesh(*uncached));
  EXPECT_EQ(first_mesh(*a)->vertices, first_mesh(*uncached)->vertices);

  // A changed file: copy a mesh, load it, touch it, load again.
  const fs::path dir = test::scratch_dir("mesh_cache");
  const fs::path copy = dir / "chassis.stl";
  fs::copy_file(test::source_dir() / "robots/pioneer3dx/meshes/chassis.stl", copy, fs::copy_options::overwrite_existing);
  const auto m1 = cache->load(copy, config::SourceRef{copy.string(), 0, ""});
  EXPECT_EQ(cache->load(copy, config::SourceRef{copy.string(), 0, ""}), m1);
  fs::last_write_time(copy, fs::last_write_time(copy) + std::chrono::seconds(5));
  EXPECT_NE(cache->load(copy, config::SourceRef{copy.string(), 0, ""}), m1);
}

TEST(UrdfLoader, ForwardKinematicsPlacesTheLaserAndCameras) {
  const auto a = load_urdf(test::source_dir() / "robots/pioneer3dx/urdf/pioneer3dx.urdf", test::repo_resolver());
  std::vector<double> q(a->joints.size(), 0.0);
  const auto poses = a->link_poses(q);
  const auto at = [&](const std::string& link) { return poses[static_cast<std::size_t>(a->link_index(link))]; };
  EXPECT_NEAR((at("laser").translation() - Eigen::Vector3d(0.12, 0, 0.357)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((at("stereo_left").translation() - at("stereo_right").translation()).norm(), 0.12, 1e-9);  // the 12 cm baseline
  // Pitching the laser down by 0.3 rad turns its x axis toward the floor.
  q[static_cast<std::size_t>(a->joint_index("laser_tilt_joint"))] = 0.3;
  const Eigen::Vector3d x_axis = a->link_poses(q)[static_cast<std::size_t>(a->link_index("laser"))].linear().col(0);
  EXPECT_NEAR(x_axis.z(), -std::sin(0.3), 1e-9);
}

TEST(UrdfLoader, CabinetDrawerIsAPrismaticJointWithLimits) {
  const auto a = load_urdf(test::source_dir() / "worlds/models/kitchen_cabinet.urdf", test::repo_resolver());
  const Joint& j = a->joints.at(0);
  EXPECT_EQ(j.type, JointType::kPrismatic);
  EXPECT_DOUBLE_EQ(j.lower, 0.0);
  EXPECT_DOUBLE_EQ(j.upper, 0.40);
  EXPECT_GT(a->links[static_cast<std::size_t>(j.child)].inertial.mass_kg, 0.0);
}

TEST(RobotLoader, DriveNamesContinuousWheelJoints) {
  const RobotModel r = load_robot(test::source_dir() / "robots/pioneer3dx/robot.yaml", test::repo_resolver());
  EXPECT_EQ(r.articulation->joints[static_cast<std::size_t>(r.left_wheel)].name, "left_wheel_joint");
  EXPECT_DOUBLE_EQ(r.drive.wheel_radius_m, 0.0975);
  EXPECT_TRUE(r.materials.count("rubber"));
}

}  // namespace
}  // namespace sim
