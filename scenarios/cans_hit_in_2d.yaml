# The same cans with the scanner held level (0.357 m): it never sees them
# and the robot runs into them. Expected: this documents the 2D blind spot
# the first paper starts from (section 2).
name: cans_hit_in_2d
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
  reactive: {perception: 2d}
assertions:
  - touches: {any_of: [can_1, can_2]}
  - progress: {min_distance: 1.0}
