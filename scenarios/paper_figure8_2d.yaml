# Figure 8 with the scanner held level: the robot does not see the cans and
# hits them (the first paper's motivation). Expected to touch a can.
name: paper_figure8_2d
family: paper
world: package://nodsim_worlds/figure8_arena.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 1
duration: 30.0
start: {x: 0.5, y: 0.6, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 2d}
assertions:
  - touches: {any_of: [can_1, can_2, can_3]}
  - progress: {min_distance: 3.0}
