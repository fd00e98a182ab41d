# A lane closed at its far end, just wider than the Pioneer (0.56 m between
# the walls' faces): no turn on the spot is safe and backing off does not
# reach the open end, so the reactive robot stops and reports blocked.
name: dead_end_lane
materials:
  paint: {rgba: [0.9, 0.9, 0.9, 1], reflectivity: 0.8, friction: 0.5}
  tile: {rgba: [0.6, 0.6, 0.6, 1], reflectivity: 0.5, friction: 0.6}
floor: {size: [8, 6], center: [0.5, 0], material: tile}
walls:
  - {name: wall_left, from: [-0.5, 0.33], to: [2.0, 0.33], height: 0.8, thickness: 0.1, material: paint}
  - {name: wall_right, from: [-0.5, -0.33], to: [2.0, -0.33], height: 0.8, thickness: 0.1, material: paint}
  - {name: wall_end, from: [2.05, -0.38], to: [2.05, 0.38], height: 0.8, thickness: 0.1, material: paint}
