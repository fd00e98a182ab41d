# Paper 1, sec. 5: stop-and-turn "avoids that the robot gets caught in dead
# ends or corners", and moving backwards is the alternative. In a lane closed
# at its far end and too narrow to turn in (its walls 9 cm from the wheels),
# neither is safe: the robot drives in, stops, tries both turns, backs off as
# far as the map shows free and then reports "blocked" instead of creeping or
# oscillating.
name: paper_dead_end_blocked
family: paper
world: package://nodsim_worlds/dead_end_lane.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 3
duration: 30.0
start: {x: 0.3, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 3d}
assertions:
  - no_contact: {}
  - progress: {min_distance: 0.5, within: 10.0}   # it drove into the lane
  - stack_status: {is: blocked, by: 30.0}
