#pragma once
#include <cmath>
#include <string_view>

#include "drivers/odometry.h"
#include "drivers/sim_time.h"
#include "drivers/velocity_command.h"
#include "nav/braking.h"
#include "nav/footprint_sweep.h"
#include "nav/freespace.h"
#include "nav/reactive_config.h"
#include "perception/virtual_map.h"

namespace nav {

// The reactive behaviours of the first paper's section 5 on the virtual
// obstacle map (slow down, stop, turn on the spot toward free space, or move
// backwards; steer toward the freespace orientation), as a state machine in
// which every state makes progress at a minimum speed or hands over within
// a bounded time (docs/reactive.md):
//
//   state         commands                                 leaves for
//   kDriving      the desired motion, slowed linearly from   kTurning when the corridor clearance c falls
//   "driving"     the slow-down to the stop distance, never  below the stop distance at the current speed
//                 below min_speed (no dead zone), capped by
//                 the braking curve; steered toward alpha_free
//   kTurning      zero until the robot stands, then a turn   kDriving when it stands and c > resume (the
//   "turning"     on the spot toward alpha_free while the    hysteresis); kBackingOff when neither direction
//                 next increment's swept footprint holds no  is safe (the other is tried once); kBlocked after
//                 map point                                  a full circle (or 1.5x its time) without a free
//                                                            corridor, or when nothing is safe
//   kBackingOff   straight back at backoff_speed into space  kTurning after backoff_distance, when the space
//   "backing_off" the map shows free                         behind is no longer free, or after 1.5x its time;
//                                                            kDriving when c > resume
//   kBlocked      zero: a dead end                           kDriving when c > resume; when it was blocked for
//   "blocked"                                                want of a safe motion, kTurning or kBackingOff
//                                                            as soon as that motion is safe
//
// Budgets per episode (from leaving kDriving until the robot has driven
// resume + backoff_distance in kDriving again), which bound the time to
// kDriving or kBlocked: one change of turn
// direction per back-off, max_backoffs back-offs, one full circle of
// turning.
// A desired motion that is not forward passes through unchanged and resets
// the machine to kDriving: the behaviours guard forward driving only.
enum class ReactiveState { kDriving, kTurning, kBackingOff, kBlocked };
std::string_view status_word(ReactiveState state);

class ReactiveAvoidance {
 public:
  explicit ReactiveAvoidance(const ReactiveConfig& config) : config_(config) {}

  // One control step at `now_ns`: adapts `desired` (from a path follower,
  // or a constant "go straight") to the obstacles. `odometry` gives the
  // speed the distances grow with and the turning and backing done so far.
  drivers::VelocityCommand step(const perception::VirtualMap& obstacles, const drivers::VelocityCommand& desired,
                                const drivers::Odometry& odometry, drivers::TimeNs now_ns);

  ReactiveState state() const { return state_; }
  std::string_view status() const { return status_word(state_); }
  bool turning() const { return state_ == ReactiveState::kTurning; }
  int turn_direction() const { return direction_; }  // +1 left, -1 right
  double last_clearance_m() const { return clearance_; }
  const ReactiveConfig& config() const { return config_; }

 private:
  struct Situation {  // what one step sees
    const perception::VirtualMap& map;
    double clearance_m;  // corridor_clearance
    double speed_mps;    // the larger of the measured and the last commanded forward speed
    double alpha_rad;    // freespace_orientation
    const drivers::Odometry& odometry;
    drivers::TimeNs now_ns;
  };

  void enter(ReactiveState state, const Situation& s);
  void end_episode_after_progress(const Situation& s);
  void update_state(const Situation& s);
  void update_turning(const Situation& s);
  void update_backing_off(const Situation& s);
  void update_blocked(const Situation& s);
  bool can_turn(const Situation& s) const;  // the current direction is safe, or the other one and a change is left
  bool can_back_off(const Situation& s) const;
  void stop_nothing_safe(const Situation& s);  // kBackingOff if it can, else kBlocked
  drivers::VelocityCommand command(const Situation& s, const drivers::VelocityCommand& desired) const;
  double drive_speed(const Situation& s, double desired_mps) const;
  bool standing(const Situation& s) const { return std::fabs(s.odometry.linear_mps) < config_.stopped_mps; }
  double seconds_in_state(const Situation& s) const { return drivers::ns_to_seconds(s.now_ns - entered_ns_); }

  ReactiveConfig config_;
  ReactiveState state_ = ReactiveState::kDriving;
  drivers::TimeNs entered_ns_ = 0;   // when state_ began
  drivers::Pose2D entry_pose_;       // the odometry pose then
  double last_yaw_rad_ = 0;          // odometry yaw at the previous step
  // The episode's budgets.
  double turned_rad_ = 0;            // signed turn, from odometry
  double turn_time_s_ = 0;           // time spent in kTurning (s)
  int direction_ = 1;                // of the turn: +1 left, -1 right
  bool flipped_ = false;             // the turn has changed direction since the last back-off
  int backoffs_ = 0;
  bool exhausted_ = false;           // kBlocked after a full circle: leaves for kDriving only
  bool episode_open_ = false;        // budgets spent since the robot last drove clear (resume + backoff distance)
  double clearance_ = 0;
  double last_linear_mps_ = 0;       // the last command's forward speed
  drivers::TimeNs last_step_ns_ = 0;
};

}  // namespace nav
