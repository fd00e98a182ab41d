# A can rolled across the robot's lane at 0.4 m/s, 1.9 m ahead of it: the
# nodding laser picks it up and the robot touches it at no time. The can is
# out of the lane before even a blind robot would get there, so this passes
# by timing (issue 16); cans_rolling_into_the_lane is the one timed to a blind
# robot's arrival, with the map required to hold the can.
name: cans_crossing_the_path
family: cans
world: package://nodsim_worlds/living_room.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 35
duration: 10.0
start: {x: 1.0, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
events:
  - {at: 0.0, place: {body: can_1, pose: {xyz: [3.4, -1.2, 0.0605]}}}
  - {at: 1.5, name: can_rolls, move: {body: can_1, velocity: [0.0, 0.4], duration: 5.0}}
snapshots:
  - {name: can_crossing, camera: chase, at: 4.5}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {with: [can_1]}
  - moved: {body: can_1, min_distance: 1.5}
  - progress: {min_distance: 0.6}
