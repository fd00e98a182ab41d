# A dining corner: a table (top 0.72-0.76 m, legs 0.04 m square) with a
# chair pushed against its south side. The gap between the chair's front
# legs and the table's legs is 0.30 m, narrower than the robot (0.381 m):
# a robot that enters it gets stuck. A clear lane runs north of the table.
name: dining
materials:
  oak_floor: {rgba: [0.62, 0.45, 0.28, 1], reflectivity: 0.45, friction: 0.6}
  wall_paint: {rgba: [0.92, 0.90, 0.85, 1], reflectivity: 0.8, friction: 0.5}
  walnut: {rgba: [0.36, 0.22, 0.12, 1], reflectivity: 0.3, friction: 0.5}
  beech: {rgba: [0.80, 0.66, 0.45, 1], reflectivity: 0.45, friction: 0.5}
floor: {size: [6.2, 4.2], center: [0.5, 0.0], material: oak_floor}
walls:
  - {name: wall_south, from: [-2.6, -2.05], to: [3.6, -2.05], height: 2.5, material: wall_paint}
  - {name: wall_north, from: [-2.6, 2.05], to: [3.6, 2.05], height: 2.5, material: wall_paint}
  - {name: wall_west, from: [-2.65, -2.0], to: [-2.65, 2.0], height: 2.5, material: wall_paint}
  - {name: wall_east, from: [3.65, -2.0], to: [3.65, 2.0], height: 2.5, material: wall_paint}
bodies:
  - name: dining_table
    static: true
    pose: {xyz: [1.5, 0.0, 0.0]}
    shapes:
      - {box: [1.2, 0.8, 0.04], pose: {xyz: [0, 0, 0.74]}, material: walnut}
      - {box: [0.04, 0.04, 0.72], pose: {xyz: [-0.56, 0.36, 0.36]}, material: walnut}
      - {box: [0.04, 0.04, 0.72], pose: {xyz: [0.56, 0.36, 0.36]}, material: walnut}
      - {box: [0.04, 0.04, 0.72], pose: {xyz: [-0.56, -0.36, 0.36]}, material: walnut}
      - {box: [0.04, 0.04, 0.72], pose: {xyz: [0.56, -0.36, 0.36]}, material: walnut}
  # The chair west of the table, its seat 0.45 m high; the gap between its
  # east legs (x = 0.60) and the table's west legs (x = 0.94) is 0.30 m.
  - name: chair
    static: true
    pose: {xyz: [0.40, -0.20, 0.0]}
    shapes:
      - {box: [0.44, 0.44, 0.04], pose: {xyz: [0, 0, 0.45]}, material: beech}
      - {box: [0.04, 0.44, 0.45], pose: {xyz: [-0.20, 0, 0.70]}, material: beech}
      - {box: [0.04, 0.04, 0.43], pose: {xyz: [0.20, 0.20, 0.215]}, material: beech}
      - {box: [0.04, 0.04, 0.43], pose: {xyz: [0.20, -0.20, 0.215]}, material: beech}
      - {box: [0.04, 0.04, 0.43], pose: {xyz: [-0.20, 0.20, 0.215]}, material: beech}
      - {box: [0.04, 0.04, 0.43], pose: {xyz: [-0.20, -0.20, 0.215]}, material: beech}
