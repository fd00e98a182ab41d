# The same edge approached at 30 degrees: the robot does not go over.
name: stairs_descending_at_an_angle
family: stairs
world: package://nodsim_worlds/hall.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 42
duration: 12.0
start: {x: 1.0, y: -1.0, yaw: 0.5236}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - never_falls: {}
  - never_enters: {min: [3.0, -2.0], max: [6.0, 2.0]}
  - no_contact: {}
  - progress: {min_distance: 0.8}
