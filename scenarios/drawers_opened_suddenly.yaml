# The drawer opens while the robot drives toward the cabinet row (it starts
# opening at 2.5 s, with the robot's front 1.5 m away); the robot sees it in
# time and touches nothing.
name: drawers_opened_suddenly
family: drawers
world: package://nodsim_worlds/kitchen.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 7
duration: 10.0
start: {x: 0.5, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
events:
  - {at: 2.5, name: drawer_opens, set_joint: {model: cabinet, joint: drawer_joint, position: 0.4}}
snapshots:
  - {name: drawer_opening, camera: chase, on: drawer_opens}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {}
  - min_clearance: {to: cabinet/drawer, distance: 0.03}
  - progress: {min_distance: 0.5}
