// What the renderer draws: URDF visuals for furniture and the robot, the
// collision shapes in their material colour for scene bodies. Which shapes
// exist, their colours and their offsets never change, so they are gathered
// once; each call only places them.
#include <map>
#include <utility>

#include "world_impl.h"

namespace sim {

using world_detail::VisualSlot;

void World::Impl::cache_visuals() {
  // URDF links each furniture body carries, in the body frame.
  std::map<const Body*, std::vector<std::pair<const Link*, Eigen::Isometry3d>>> links;
  for (const auto& m : models) {
    const Articulation& a = *m.instance->articulation;
    const world_detail::LinkGroups groups = world_detail::group_links(a, false);
    const auto poses = a.link_poses(m.instance->initial_positions);
    for (std::size_t l = 0; l < a.links.size(); ++l) {
      const auto g = static_cast<std::size_t>(groups.group_of_link[l]);
      const auto root = static_cast<std::size_t>(groups.root_link_of_group[g]);
      links[m.group_bodies[g]].emplace_back(&a.links[l], poses[root].inverse() * poses[l]);
    }
  }
  visual_slots.assign(bodies.size(), {});
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Body* b = bodies[i].get();
    std::vector<VisualSlot>& slots = visual_slots[i];
    if (b == robot_body) {
      // The robot is one body, but its wheels and laser turn: its links are
      // posed with the joint state of the moment.
      const Articulation& a = *robot->articulation;
      for (std::size_t l = 0; l < a.links.size(); ++l) {
        for (const auto& v : a.links[l].visuals) {
          slots.push_back({VisualSlot::Frame::kRobotLink, Eigen::Isometry3d::Identity(), static_cast<int>(l), v.pose,
                           &v.geometry, v.rgba});
        }
      }
    } else if (const auto it = links.find(b); it != links.end()) {
      for (const auto& [link, in_body] : it->second) {
        for (const auto& v : link->visuals) slots.push_back({VisualSlot::Frame::kModelLink, in_body, -1, v.pose, &v.geometry, v.rgba});
      }
    } else {
      for (const auto& shape : b->shapes) {
        slots.push_back({VisualSlot::Frame::kBody, Eigen::Isometry3d::Identity(), -1, shape.pose, shape.geometry,
                         shape.material != nullptr ? shape.material->rgba : Material{}.rgba});
      }
    }
  }
}

std::vector<PlacedVisual> World::visuals() const {
  const Impl& s = *impl_;
  std::vector<Eigen::Isometry3d> robot_links;
  if (s.robot_body != nullptr) robot_links = s.robot->articulation->link_poses(s.robot_joints);
  std::vector<PlacedVisual> out;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const Impl::Body& b = *s.bodies[i];
    const Eigen::Isometry3d pose = b.body_pose();
    for (const VisualSlot& v : s.visual_slots[i]) {
      // The products keep the order (pose * link) * offset of the first
      // implementation: the rendered pixels depend on the last bit.
      switch (v.frame) {
        case VisualSlot::Frame::kBody:
          out.push_back({b.name, pose * v.offset, v.geometry, v.rgba});
          break;
        case VisualSlot::Frame::kModelLink:
          out.push_back({b.name, pose * v.link_in_body * v.offset, v.geometry, v.rgba});
          break;
        case VisualSlot::Frame::kRobotLink:
          out.push_back({b.name, pose * robot_links[static_cast<std::size_t>(v.robot_link)] * v.offset, v.geometry, v.rgba});
          break;
      }
    }
  }
  return out;
}

}  // namespace sim
