# A can rolled across the robot's lane at 0.4 m/s, 1.6 m ahead of it, timed
# so that a robot that does not see it hits it (the level 2D scanner passes
# over a can: cans_crossing_blind_2d in tests/fixtures/broken_stack touches it
# at 4.6 s): the nodding laser must pick it up (obstacle_at the can where it
# rolls, before it is in the lane) and the robot touch it at no time.
# cans_crossing_the_path rolls its can out of the lane before even a blind
# robot arrives; this one can fail. Known limit (issue 16's note): at
# 0.5 m/s (--set task.velocity.linear=0.5) the robot stops with its front in
# the can's path and the can rolls into it at 4.2 s.
name: cans_rolling_into_the_lane
family: cans
world: package://nodsim_worlds/living_room.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 35
duration: 10.0
start: {x: 1.0, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
events:
  - {at: 0.0, place: {body: can_1, pose: {xyz: [2.6, -1.2, 0.0605]}}}
  - {at: 1.5, name: can_rolls, move: {body: can_1, velocity: [0.0, 0.4], duration: 5.0}}
snapshots:
  - {name: can_crossing, camera: chase, at: 4.5}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {with: [can_1]}
  # Rolling in, 0.6 m to 0 m from the lane's middle; 0.2 m: at 0.4 m/s the can outruns
  # the points a sweep left ~0.4 s before (the level scanner's closest: 1.3 m).
  - obstacle_at: {body: can_1, tolerance: 0.2, after: 3.0, by: 4.5}
  - moved: {body: can_1, min_distance: 1.5}
  - progress: {min_distance: 0.6}
