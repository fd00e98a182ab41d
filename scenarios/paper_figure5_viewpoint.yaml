# The second paper's reference task (Figure 5, Table 3): find the box, plan
# a viewpoint behind it and get there by the free side, never touching the
# protruding bar only the stereo pair sees. Ten trials over seeds; the
# summary has the success rate and the execution time (mean, stddev), as
# Table 3 row (b): the point cloud processing on a workstation (the compute
# model, stack/compute_model.h: each frame's results 0.91 s late), the
# simplified pipeline of sec. 3.2 (no SOR; the matcher's speckle filter,
# stereo_image_proc's default, in its place), wheel slip growing with
# acceleration. The robot must still be at the viewpoint when the run ends
# (no end_on_goal, issue 13), and the box be the stack's committed target.
name: paper_figure5_viewpoint
family: paper
world: package://nodsim_worlds/figure5_box.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 1
duration: 45.0
start: {x: 0.0, y: 0.0, yaw: 0.0}
task: {viewpoint: {}}
sensors: {odometry: {slip_per_accel: 0.05}}
stack:
  viewpoint: {fusion: {sor_enabled: false, speckle_size: 100}, compute: {distributed: true}}
trials:
  seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  min_success_rate: 0.8   # the paper's row (b): 80%
assertions:
  - ends_at_viewpoint: {body: target, standoff: 0.6, tolerance: 0.3, yaw_tolerance: 0.5, from: start}   # sec. 5: (1.6 + 0.3 + 0.6, 0), facing back, still there at the end
  - targets: {body: target, tolerance: 0.1}   # the box committed to, not the bar
  - no_contact: {}
  - progress: {min_distance: 2.0, within: 45.0}   # round the box: at least the 2.5 m straight to its viewpoint, less the tolerance
  - detects: {body: target, tolerance: 0.15, by: 10.0}
  - never_enters: {min: [1.45, -1.1], max: [1.75, -0.2]}   # under the bar: the blocked side
