#pragma once
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/geometry.h"
#include "sim/mass_properties.h"
#include "sim/package_resolver.h"

namespace sim {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };
const char* joint_type_name(JointType type);

struct Visual {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the link frame
  Geometry geometry;
  std::array<double, 4> rgba = {0.7, 0.7, 0.7, 1.0};     // URDF material colour, each in [0, 1]
  std::string material;                                   // URDF material name ("" if none)
};

struct Link {
  std::string name;
  MassProperties inertial;          // in the link frame; mass 0 for massless mount links
  std::vector<Shape> collisions;    // in the link frame
  std::vector<Visual> visuals;      // in the link frame
  int line = 0;                     // line of <link> in the source, for errors
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent = -1;                                           // index into links
  int child = -1;                                            // index into links
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit axis in the joint frame
  double lower = 0.0;     // position limit (rad or m); continuous joints have none
  double upper = 0.0;     // position limit (rad or m)
  double effort = 0.0;    // max force or torque (N or N m)
  double velocity = 0.0;  // max speed (rad/s or m/s)
  int line = 0;
};

// A tree of links and joints as loaded from URDF. Immutable once loaded.
struct Articulation {
  std::string name;
  std::filesystem::path source;
  std::vector<Link> links;    // links[0] is the root
  std::vector<Joint> joints;  // ordered so that a joint's parent link is placed before its child
  std::size_t meshes_loaded = 0;

  int link_index(const std::string& link) const;    // -1 when absent
  int joint_index(const std::string& joint) const;  // -1 when absent
  // Each link's pose relative to the root for joint positions q (one per
  // joint; fixed joints ignore theirs).
  std::vector<Eigen::Isometry3d> link_poses(const std::vector<double>& q) const;
};

// The transform a joint adds at position q (rad or m).
Eigen::Isometry3d joint_motion(const Joint& joint, double q);

// Loads a URDF through urdfdom. Malformed XML, dangling joint links, bad
// numbers, unsupported joints and unloadable meshes throw config::LoadError naming the
// file and line.
std::shared_ptr<const Articulation> load_urdf(const std::filesystem::path& file,
                                              const PackageResolver& resolver);

}  // namespace sim
