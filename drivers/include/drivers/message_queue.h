#pragma once
#include <deque>
#include <utility>

namespace drivers {

// What LaserDriver::next_scan and StereoDriver::next_frame do with a
// driver's queue of unread messages: move the oldest into `out`; false when
// none is waiting. One definition for every driver (simulated, ROS, replay).
template <class T>
bool pop_oldest(std::deque<T>* queue, T* out) {
  if (queue->empty()) return false;
  *out = std::move(queue->front());
  queue->pop_front();
  return true;
}

}  // namespace drivers
