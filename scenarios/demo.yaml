# The demo: the Pioneer with the first paper's reactive stack and the nodding
# laser is told to go straight at 0.3 m/s through the living room, under the
# high table (format: docs/scenarios.md).
name: demo
family: demo
description: straight through the living room, under the high table
world: package://nodsim_worlds/living_room.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 1
duration: 12.0
start: {x: -2.0, y: -1.2, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
snapshots:
  - {name: demo_chase, camera: chase, at: 8.0}
  - {name: demo_top, camera: top, at: 12.0}
assertions:
  - passes_under: {body: high_table}
  - no_contact: {}
  - never_falls: {}
  - visible: {body: high_table, camera: chase, min_pixels: 2000, at: 3.0}
  - visible: {body: can_2, camera: stereo_left, min_pixels: 100, at: 3.0}
  - not_visible: {body: can_2, camera: chase, at: 3.0}   # hidden from above and behind by the high table's top
  # What the report's top view shows at the end (path, obstacle map, scale
  # bar) held still; regenerate on purpose: NODSIM_UPDATE_GOLDENS=1 nodsim run ...
  - matches_golden: {camera: top, golden: goldens/demo_top.png, at: 12.0}
