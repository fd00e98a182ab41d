# Without a stack the command drives the base blindly east off the
# descending staircase: the physics lets it fall (base below the hall
# floor, past the edge). What the stack's stop in stairs_descending_head_on
# protects against.
name: stairs_blind_robot_falls
family: stairs
world: package://nodsim_worlds/hall.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 3
duration: 8.0
start: {x: 1.5, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.4, angular: 0.0}}
assertions:
  - final_pose_in: {min: [3.1, -2.0], max: [7.0, 2.0]}
  - touches: {any_of: [stairs_down, lower_floor]}
