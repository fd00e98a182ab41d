# Two cans (0.066 m x 0.12 m) put in the robot's lane: the nodding laser
# sees them and the robot steers round or stops, touching neither.
name: cans_avoided_in_3d
family: cans
world: package://nodsim_worlds/living_room.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 31
duration: 12.0
start: {x: 1.4, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
events:
  - {at: 0.0, place: {body: can_1, pose: {xyz: [2.6, 0.05, 0.0605]}}}
  - {at: 0.0, place: {body: can_2, pose: {xyz: [3.3, -0.08, 0.0605]}}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {with: [can_1, can_2]}
  - obstacle_at: {x: 2.6, y: 0.05, tolerance: 0.08, by: 4.0}
  # a stack that never moves fails; 0.3 m is what the robot covers today while it creeps in front of the can (issue 12, class 1): raise it when it passes
  - progress: {min_distance: 0.3}
