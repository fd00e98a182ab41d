# Living room, 7 x 5 m (format: docs/worlds.md). The low couch table's top
# (0.38-0.42 m) is below the robot's top (0.535 m) and above a horizontal
# laser's plane (0.357 m): a 2D scanner sees only its legs. The high table's
# top (0.72-0.76 m) clears the robot, whose 0.381 m width fits between the
# legs (0.86 m apart across, 1.5 m along).
name: living_room
materials:
  oak_floor: {rgba: [0.62, 0.45, 0.28, 1], reflectivity: 0.45, friction: 0.6}
  wall_paint: {rgba: [0.92, 0.90, 0.85, 1], reflectivity: 0.8, friction: 0.5}
  walnut: {rgba: [0.36, 0.22, 0.12, 1], reflectivity: 0.3, friction: 0.5}
  black_lacquer: {rgba: [0.04, 0.04, 0.04, 1], reflectivity: 0.03, friction: 0.5}
  chrome: {rgba: [0.85, 0.85, 0.88, 1], reflectivity: 0.9, round_metal: true, friction: 0.3}
  fabric: {rgba: [0.30, 0.35, 0.45, 1], reflectivity: 0.35, textureless: true, friction: 0.8}
  can_aluminium: {rgba: [0.80, 0.10, 0.10, 1], reflectivity: 0.7, friction: 0.4}
floor: {size: [7.2, 5.2], center: [0.5, 0.0], material: oak_floor}
walls:
  - {name: wall_south, from: [-3.0, -2.55], to: [4.0, -2.55], height: 2.5, material: wall_paint}
  - {name: wall_north, from: [-3.0, 2.55], to: [4.0, 2.55], height: 2.5, material: wall_paint}
  - {name: wall_west, from: [-3.05, -2.5], to: [-3.05, 2.5], height: 2.5, material: wall_paint}
  - {name: wall_east, from: [4.05, -2.5], to: [4.05, 2.5], height: 2.5, material: wall_paint}
bodies:
  - name: couch
    static: true
    pose: {xyz: [0.8, 2.1, 0.0]}
    shapes:
      - {box: [2.0, 0.8, 0.45], pose: {xyz: [0, 0, 0.225]}, material: fabric}
      - {box: [2.0, 0.2, 0.45], pose: {xyz: [0, 0.3, 0.675]}, material: fabric}
  - name: couch_table
    static: true
    pose: {xyz: [0.8, 1.0, 0.0]}
    shapes:
      - {box: [1.0, 0.6, 0.04], pose: {xyz: [0, 0, 0.40]}, material: walnut}
      - {box: [0.04, 0.04, 0.38], pose: {xyz: [0.46, 0.26, 0.19]}, material: black_lacquer}
      - {box: [0.04, 0.04, 0.38], pose: {xyz: [-0.46, 0.26, 0.19]}, material: black_lacquer}
      - {box: [0.04, 0.04, 0.38], pose: {xyz: [0.46, -0.26, 0.19]}, material: black_lacquer}
      - {box: [0.04, 0.04, 0.38], pose: {xyz: [-0.46, -0.26, 0.19]}, material: black_lacquer}
  - name: high_table
    static: true
    pose: {xyz: [0.5, -1.2, 0.0]}
    shapes:
      - {box: [1.6, 1.0, 0.04], pose: {xyz: [0, 0, 0.74]}, material: walnut}
      - {cylinder: {radius: 0.02, length: 0.72}, pose: {xyz: [0.75, 0.45, 0.36]}, material: chrome}
      - {cylinder: {radius: 0.02, length: 0.72}, pose: {xyz: [-0.75, 0.45, 0.36]}, material: chrome}
      - {cylinder: {radius: 0.02, length: 0.72}, pose: {xyz: [0.75, -0.45, 0.36]}, material: chrome}
      - {cylinder: {radius: 0.02, length: 0.72}, pose: {xyz: [-0.75, -0.45, 0.36]}, material: chrome}
  - name: can_1
    mass: 0.35
    pose: {xyz: [2.8, 0.4, 0.06]}
    shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]
  - name: can_2
    mass: 0.35
    pose: {xyz: [3.0, -0.3, 0.06]}
    shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]
