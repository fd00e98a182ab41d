# Head-on toward the hall's descending stair (the floor ends at x = 3.0 m):
# below-floor beams make artificial obstacles at the edge (paper 1, sec.
# 4.3), the robot stops with its front 5-50 cm short of it.
name: stairs_descending_head_on
family: stairs
world: package://nodsim_worlds/hall.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 41
duration: 10.0
start: {x: 1.2, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - never_falls: {}
  - stops_before_edge: {from: [3.0, -2.0], to: [3.0, 2.0], min: 0.05, max: 0.5}
  # Pictures at its first rest: the level stereo camera (0.52 m up, +-7.5 deg)
  # cannot see the drop it stopped at, only the nodding laser can; a scene
  # camera behind it sees the floor below.
  - not_visible: {body: stairs_down, camera: stereo_left, at: rest}
  - visible: {body: lower_floor, camera: chase, at: rest, min_pixels: 5000}
