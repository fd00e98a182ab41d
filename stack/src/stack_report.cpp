#include "stack/stack_report.h"

namespace stack {

std::string_view status_word(ViewpointStack::State state) {
  switch (state) {
    case ViewpointStack::State::kSearching: return "searching";
    case ViewpointStack::State::kDriving: return "driving";
    case ViewpointStack::State::kReached: return "reached";
    case ViewpointStack::State::kUnreachable: return "unreachable";
    case ViewpointStack::State::kNothingFound: return "nothing_found";
  }
  return "";
}

drivers::StackReport report_of(const ReactiveStack& stack, drivers::TimeNs now) {
  drivers::StackReport r;
  r.stamp_ns = now;
  r.status = std::string(stack.status());
  r.has_obstacles = true;
  const auto& map = stack.maps().obstacles();
  for (int b = 0; b < map.size(); ++b) {
    const auto& p = map.at(b);
    if (!p.dummy) r.obstacles.push_back({p.x_m, p.y_m, p.z_m});
  }
  return r;
}

drivers::StackReport report_of(const ViewpointStack& stack, drivers::TimeNs now) {
  drivers::StackReport r;
  r.stamp_ns = now;
  r.status = std::string(status_word(stack.state()));
  r.has_objects = true;
  const drivers::Pose2D& at = stack.objects_pose();
  for (const auto& o : stack.objects()) {
    const Eigen::Vector2d xy = drivers::apply(at, o.centroid.head<2>());
    r.objects.push_back({xy.x(), xy.y(), o.centroid.z()});
  }
  if (const auto& t = stack.target()) {
    r.target = drivers::Point3{t->centre_odom.x(), t->centre_odom.y(), t->centre_odom.z()};
    r.target_selected_at = t->selected_at;
  }
  return r;
}

}  // namespace stack
