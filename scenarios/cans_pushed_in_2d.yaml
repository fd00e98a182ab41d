# A can the level scanner cannot see is hit and pushed along: the contact
# is physical (Bullet), not a flag.
name: cans_pushed_in_2d
family: cans
world: package://nodsim_worlds/living_room.yaml
robot: package://pioneer3dx/robot.yaml
package_path: [../robots, ../worlds]
seed: 33
duration: 8.0
start: {x: 1.4, y: 0.0, yaw: 0.0}
task: {velocity: {linear: 0.3, angular: 0.0}}
events:
  - {at: 0.0, place: {body: can_1, pose: {xyz: [2.3, 0.0, 0.0605]}}}
sensors: {stereo: {enabled: false}}   # the first paper's robot has only the nodding laser
stack:
  reactive: {perception: 2d}
assertions:
  - touches: {any_of: [can_1]}
  - moved: {body: can_1, min_distance: 0.2}
  - progress: {min_distance: 1.0}
