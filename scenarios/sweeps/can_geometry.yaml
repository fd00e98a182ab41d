# Where avoidance breaks (issue 14's geometry sweep): the first can of
# cans_avoided_in_3d moved across the robot's path and resized. The can is
# placed by the scenario's first event, so its lateral offset is that
# event's pose; its radius is the world's (world.bodies.NAME...). The
# scenario's obstacle_at assertion names the can's usual place, so off it
# that assertion fails by design: read no_contact in results.csv.
name: can_geometry
scenarios: [../cans_avoided_in_3d.yaml]
seeds: [1, 2, 3, 4, 5]
parameters:
  - path: events[0].place.pose.xyz[1]
    values: [-0.3, -0.15, 0.05, 0.2]
  - path: world.bodies.can_1.shapes[0].cylinder.radius
    values: [0.02, 0.033, 0.06]
