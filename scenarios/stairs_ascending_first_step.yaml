# West toward the ascending stair: its first riser (0.17 m, at x = -2.0 m)
# is an obstacle in the virtual map and the robot stops before it.
name: stairs_ascending_first_step
family: stairs
world: package://nodsim_worlds/hall.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 43
duration: 10.0
start: {x: -0.3, y: 0.0, yaw: 3.14159265}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - obstacle_at: {x: -2.0, y: 0.0, tolerance: 0.1, by: 6.0}
  - no_contact: {with: [stairs_up]}
  - never_enters: {min: [-4.5, -2.0], max: [-2.0, 2.0]}  # onto the steps
  - progress: {min_distance: 0.8, within: 10.0}            # it drove up to the riser
