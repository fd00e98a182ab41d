# The cabinet drawer opens while the robot drives toward the cabinet row;
# with no stack yet the robot is blind and runs into it.
name: kitchen_drawer
world: package://nodsim_worlds/kitchen.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 7
duration: 6.0
start: {x: 0.5, y: 0.0, yaw: 0.0}
command: {linear: 0.3, angular: 0.0}
events:
  - {at: 1.0, set_joint: {model: cabinet, joint: drawer_joint, position: 0.4}}
