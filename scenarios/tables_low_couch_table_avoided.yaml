# Straight at the couch table's long side: its top (0.38-0.42 m) is below
# the robot's top and above a level scanner's plane. The nodding laser sees
# it; the robot stops before its front gets under the top (near edge y = 0.7).
name: tables_low_couch_table_avoided
family: tables
world: package://nodsim_worlds/living_room.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 12
duration: 10.0
start: {x: 0.8, y: -0.6, yaw: 1.5707963}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {}
  - never_enters: {min: [0.3, 0.7], max: [1.3, 1.3]}
  - obstacle_at: {x: 0.8, y: 0.72, tolerance: 0.15, by: 6.0}
  - progress: {min_distance: 0.4}
