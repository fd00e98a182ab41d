# North between a chair and the dining table: the gap between the chair's
# east legs and the table's west legs is 0.30 m, narrower than the robot
# (0.381 m). The robot must not drive into it (and touches nothing).
name: tables_leg_gap_not_entered
family: tables
world: package://nodsim_worlds/dining.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 13
duration: 10.0
start: {x: 0.77, y: -1.5, yaw: 1.5707963}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {}
  - never_enters: {min: [0.62, -0.38], max: [0.92, 0.0]}
  - progress: {min_distance: 0.5}
