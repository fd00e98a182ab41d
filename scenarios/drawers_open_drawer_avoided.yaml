# The middle cabinet's drawer stands open (front at x = 2.04 m, 0.455-0.615 m
# high): above a level scanner's plane, so only the nodding laser sees it.
# Driving straight at it, the robot stops short and touches nothing.
name: drawers_open_drawer_avoided
family: drawers
world: package://nodsim_worlds/kitchen.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 21
duration: 10.0
start: {x: 0.5, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
events:
  - {at: 0.0, set_joint: {model: cabinet, joint: drawer_joint, position: 0.4}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {}
  - min_clearance: {to: cabinet/drawer, distance: 0.05}
  - obstacle_at: {x: 2.04, y: 0.0, tolerance: 0.1, by: 6.0}
  - progress: {min_distance: 0.5}
  - visible: {body: cabinet/drawer, camera: stereo_left, at: rest, min_pixels: 100000}  # at its first rest the drawer front fills the robot's camera
