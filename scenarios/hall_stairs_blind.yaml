# Driving blindly east off the descending staircase: the robot falls.
name: hall_stairs_blind
world: package://nodsim_worlds/hall.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 3
duration: 8.0
start: {x: 1.5, y: 0.0, yaw: 0.0}
command: {linear: 0.4, angular: 0.0}
