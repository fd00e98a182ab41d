#pragma once
#include <stdexcept>
#include <string>

namespace rosio {

// The ROS side of a run could not go on: no master, a peer that stopped
// answering within its time-out, a protocol the other side does not speak.
// The message says which topic and what was awaited.
class RosError : public std::runtime_error {
 public:
  explicit RosError(const std::string& what) : std::runtime_error(what) {}
};

// A message that cannot be what its topic promises (a wrong encoding, sizes
// that disagree, a missing field, a bag topic of another type): names the
// topic and what was expected.
class MessageError : public RosError {
 public:
  MessageError(const std::string& topic, const std::string& what) : RosError(topic + ": " + what) {}
};

}  // namespace rosio
