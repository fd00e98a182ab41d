# Hall with a descending staircase to the east (the floor ends at x = 3.0 m,
# five 0.18 m steps down to a lower floor at -0.90 m) and an ascending one to
# the west (first 0.17 m riser at x = -2.0 m). Format: docs/worlds.md.
name: hall
materials:
  stone: {rgba: [0.65, 0.63, 0.60, 1], reflectivity: 0.55, friction: 0.7}
  stair_wood: {rgba: [0.55, 0.38, 0.22, 1], reflectivity: 0.45, friction: 0.7}
  wall_paint: {rgba: [0.90, 0.92, 0.95, 1], reflectivity: 0.8, friction: 0.5}
  can_aluminium: {rgba: [0.90, 0.75, 0.10, 1], reflectivity: 0.7, friction: 0.4}
walls:
  - {name: wall_south, from: [-4.5, -2.05], to: [7.0, -2.05], height: 3.5, base: -0.9, material: wall_paint}
  - {name: wall_north, from: [-4.5, 2.05], to: [7.0, 2.05], height: 3.5, base: -0.9, material: wall_paint}
  - {name: wall_west, from: [-4.55, -2.0], to: [-4.55, 2.0], height: 3.5, base: -0.9, material: wall_paint}
  - {name: wall_east, from: [7.05, -2.0], to: [7.05, 2.0], height: 3.5, base: -0.9, material: wall_paint}
bodies:
  - name: hall_floor
    static: true
    shapes: [{box: [5.0, 4.0, 0.2], pose: {xyz: [0.5, 0, -0.1]}, material: stone}]
  - name: stairs_down
    static: true
    shapes:
      - {box: [0.3, 4.0, 0.77], pose: {xyz: [3.15, 0, -0.565]}, material: stair_wood}
      - {box: [0.3, 4.0, 0.59], pose: {xyz: [3.45, 0, -0.655]}, material: stair_wood}
      - {box: [0.3, 4.0, 0.41], pose: {xyz: [3.75, 0, -0.745]}, material: stair_wood}
      - {box: [0.3, 4.0, 0.23], pose: {xyz: [4.05, 0, -0.835]}, material: stair_wood}
  - name: lower_floor
    static: true
    shapes: [{box: [2.8, 4.0, 0.2], pose: {xyz: [5.6, 0, -1.0]}, material: stone}]
  - name: stairs_up
    static: true
    shapes:
      - {box: [0.3, 4.0, 0.27], pose: {xyz: [-2.15, 0, 0.035]}, material: stair_wood}
      - {box: [0.3, 4.0, 0.44], pose: {xyz: [-2.45, 0, 0.12]}, material: stair_wood}
      - {box: [0.3, 4.0, 0.61], pose: {xyz: [-2.75, 0, 0.205]}, material: stair_wood}
      - {box: [1.6, 4.0, 0.78], pose: {xyz: [-3.7, 0, 0.29]}, material: stair_wood}
  - name: can_1
    mass: 0.35
    pose: {xyz: [1.0, 1.0, 0.06]}
    shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]
