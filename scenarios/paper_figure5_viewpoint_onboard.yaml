# The second paper's reference task (Figure 5) as Table 3's row (a): all
# the processing on the robot's laptop (the compute model,
# stack/compute_model.h): a frame of the simplified pipeline takes 3.44 s
# there and holds the control steps back, the base's watchdog (2 s) stops
# the robot between commands, the stop-and-go makes the wheels slip, and
# each cloud joins the map seconds late. Compare paper_figure5_viewpoint
# (row (b), distributed): the paper has 60% / 42.7 s against 80% / 30.7 s.
# The robot must still be at the viewpoint when the run ends (no
# end_on_goal, issue 13), and the box be the stack's committed target.
name: paper_figure5_viewpoint_onboard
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
  viewpoint: {fusion: {sor_enabled: false, speckle_size: 100}, compute: {}}
trials:
  seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  min_success_rate: 0.6   # the paper's row (a): 60%
assertions:
  - ends_at_viewpoint: {body: target, standoff: 0.6, tolerance: 0.3, yaw_tolerance: 0.5, from: start}   # sec. 5: (1.6 + 0.3 + 0.6, 0), facing back, still there at the end
  - targets: {body: target, tolerance: 0.1}   # the box committed to, not the bar
  - no_contact: {}
  - progress: {min_distance: 2.0, within: 45.0}   # round the box: at least the 2.5 m straight to its viewpoint, less the tolerance
  - detects: {body: target, tolerance: 0.15, by: 10.0}
  - never_enters: {min: [1.45, -1.1], max: [1.75, -0.2]}   # under the bar: the blocked side
