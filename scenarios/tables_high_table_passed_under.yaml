# The high table's top (0.72-0.76 m) clears the robot (0.535 m), its chrome
# legs (0.86 m apart across) let it through: the 3D robot drives under it.
name: tables_high_table_passed_under
family: tables
world: package://nodsim_worlds/living_room.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 11
duration: 12.0
start: {x: -1.5, y: -1.2, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - passes_under: {body: high_table}
  - no_contact: {with: [high_table]}
  - reaches: {min: [1.5, -2.0], max: [4.0, -0.4], by: 12.0}  # out the far side
  - not_visible: {body: pioneer3dx, camera: top, within: [0, 12.0]}  # seen from above, the top hid it: it went under
