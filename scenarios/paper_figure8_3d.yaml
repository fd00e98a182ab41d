# The first paper's Figure 8 with the nodding laser: told to go straight,
# the robot avoids the three cans and leaves through the exit (y > 2.6 m).
name: paper_figure8_3d
family: paper
world: package://nodsim_worlds/figure8_arena.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 1
duration: 40.0
start: {x: 0.5, y: 0.6, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
snapshots:
  - {name: figure8_3d_overview, camera: top, at: 20.0}
assertions:
  - no_contact: {with: [can_1, can_2, can_3]}
  - never_falls: {}
  - reaches: {min: [2.9, 2.7], max: [10.0, 10.0], by: 40.0}  # out through the exit
  - progress: {min_distance: 3.0, within: 40.0}
