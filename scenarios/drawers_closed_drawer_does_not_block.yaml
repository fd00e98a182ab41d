# Along the cabinet row, 0.3 m off the closed fronts (x = 2.445 m): closed
# drawers are flush with the carcass, so the lane stays free and the robot
# drives its whole length without stopping.
name: drawers_closed_drawer_does_not_block
family: drawers
world: package://nodsim_worlds/kitchen.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 23
duration: 9.0
start: {x: 1.95, y: -1.5, yaw: 1.5707963}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {}
  - reaches: {min: [1.2, 0.6], max: [2.3, 2.0], by: 9.0}   # the lane's far end in time: it never stopped for long
  - progress: {min_distance: 2.0, within: 9.0}                # most of the lane at 0.3 m/s: no long stop
