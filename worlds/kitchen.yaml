# Kitchen, 5 x 4 m (format: docs/worlds.md). A row of base cabinets along the
# east wall faces -x; the middle one's drawer opens into the room at 0.455-0.615
# m, above a horizontal laser's plane and below the robot's top.
name: kitchen
materials:
  tile: {rgba: [0.80, 0.80, 0.76, 1], reflectivity: 0.6, friction: 0.5}
  wall_paint: {rgba: [0.95, 0.95, 0.92, 1], reflectivity: 0.8, friction: 0.5}
  cabinet_white: {rgba: [0.93, 0.92, 0.88, 1], reflectivity: 0.85, textureless: true, friction: 0.5}
  countertop: {rgba: [0.25, 0.22, 0.20, 1], reflectivity: 0.2, friction: 0.5}
  steel: {rgba: [0.80, 0.80, 0.82, 1], reflectivity: 0.9, round_metal: true, friction: 0.3}
  pine: {rgba: [0.78, 0.62, 0.40, 1], reflectivity: 0.5, friction: 0.5}
  can_aluminium: {rgba: [0.10, 0.20, 0.80, 1], reflectivity: 0.7, friction: 0.4}
floor: {size: [5.2, 4.2], center: [0.5, 0.0], material: tile}
walls:
  - {name: wall_south, from: [-2.0, -2.05], to: [3.0, -2.05], height: 2.5, material: wall_paint}
  - {name: wall_north, from: [-2.0, 2.05], to: [3.0, 2.05], height: 2.5, material: wall_paint}
  - {name: wall_west, from: [-2.05, -2.0], to: [-2.05, 2.0], height: 2.5, material: wall_paint}
  - {name: wall_east, from: [3.05, -2.0], to: [3.05, 2.0], height: 2.5, material: wall_paint}
models:
  - {name: cabinet_left, urdf: "package://nodsim_worlds/models/kitchen_cabinet.urdf", pose: {xyz: [2.72, 0.6, 0], rpy: [0, 0, 3.14159265]}}
  - {name: cabinet, urdf: "package://nodsim_worlds/models/kitchen_cabinet.urdf", pose: {xyz: [2.72, 0.0, 0], rpy: [0, 0, 3.14159265]}, joints: {drawer_joint: 0.0}}
  - {name: cabinet_right, urdf: "package://nodsim_worlds/models/kitchen_cabinet.urdf", pose: {xyz: [2.72, -0.6, 0], rpy: [0, 0, 3.14159265]}}
bodies:
  - name: fridge
    static: true
    pose: {xyz: [2.7, 1.5, 0]}
    shapes: [{box: [0.6, 0.65, 1.8], pose: {xyz: [0, 0, 0.9]}, material: steel}]
  - name: kitchen_table
    static: true
    pose: {xyz: [-0.8, -1.2, 0]}
    shapes:
      - {box: [1.2, 0.8, 0.04], pose: {xyz: [0, 0, 0.74]}, material: pine}
      - {box: [0.05, 0.05, 0.72], pose: {xyz: [0.55, 0.35, 0.36]}, material: pine}
      - {box: [0.05, 0.05, 0.72], pose: {xyz: [-0.55, 0.35, 0.36]}, material: pine}
      - {box: [0.05, 0.05, 0.72], pose: {xyz: [0.55, -0.35, 0.36]}, material: pine}
      - {box: [0.05, 0.05, 0.72], pose: {xyz: [-0.55, -0.35, 0.36]}, material: pine}
  - name: can_1
    mass: 0.35
    pose: {xyz: [0.5, 1.2, 0.06]}
    shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]
  - name: can_2
    mass: 0.35
    pose: {xyz: [1.0, -1.0, 0.06]}
    shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]
