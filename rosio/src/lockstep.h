#pragma once
// The lockstep handshake's two messages (std_msgs/Int64MultiArray, labelled):
//  lockstep (sim -> stack): [stamp_ns, then how many messages the sim has sent
//    so far on each input topic, end (1: the run is over)];
//  ack (stack -> sim): [stamp_ns of the instant (-1: hello), the stack's next
//    deadline (ns), then how many messages it has sent so far on each output].
// Counts, not sequence numbers per message: ROS orders messages within a
// topic but not across topics, so each side waits until it holds as many
// as the other says it sent before acting on an instant.
#include <cstdint>
#include <string>
#include <vector>

namespace rosio::detail {

inline const std::vector<std::string> kLockstepLabels = {"stamp_ns", "scans", "joint_states", "frames", "odometry", "desired", "goal", "end"};
inline const std::vector<std::string> kAckLabels = {"stamp_ns", "next_deadline_ns", "cmd_vel", "servo", "status", "obstacles", "objects"};

struct InputCounts {
  std::int64_t scans = 0, joints = 0, frames = 0, odometry = 0, desired = 0, goal = 0;
  bool covers(const InputCounts& o) const {
    return scans >= o.scans && joints >= o.joints && frames >= o.frames && odometry >= o.odometry && desired >= o.desired && goal >= o.goal;
  }
};

struct AckCounts {
  std::int64_t cmd_vel = 0, servo = 0, status = 0, obstacles = 0, objects = 0;
  bool covers(const AckCounts& o) const {
    return cmd_vel >= o.cmd_vel && servo >= o.servo && status >= o.status && obstacles >= o.obstacles && objects >= o.objects;
  }
};

}  // namespace rosio::detail
