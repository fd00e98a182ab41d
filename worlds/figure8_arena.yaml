# The first paper's Figure 8 experiment: an arena bounded by walls with the
# exit in the opposite corner (x from 3.2 to 4.0 m on the north side) and
# three cans on the floor in the robot's way. A level 2D scanner
# (0.357 m) never sees the 0.12 m cans; the nodding laser does. The arena
# stands in a hall whose walls close the floor: a robot that left through the
# exit wanders on rather than driving off the world's edge (a blind 2D robot
# would otherwise fall, and a run at three times its length would judge the
# fall, not the experiment).
name: figure8_arena
materials:
  grey: {rgba: [0.55, 0.55, 0.55, 1], reflectivity: 0.5, friction: 0.6}
  wall_paint: {rgba: [0.90, 0.90, 0.86, 1], reflectivity: 0.8, friction: 0.5}
  can_aluminium: {rgba: [0.80, 0.10, 0.10, 1], reflectivity: 0.5, friction: 0.6}
floor: {size: [20, 20], center: [0, 0], material: grey}
bodies:
  - {name: wall_south, static: true, pose: {xyz: [2.0, -0.05, 0.4]}, shapes: [{box: [4.2, 0.1, 0.8], material: wall_paint}]}
  - {name: wall_west, static: true, pose: {xyz: [-0.05, 1.25, 0.4]}, shapes: [{box: [0.1, 2.6, 0.8], material: wall_paint}]}
  - {name: wall_east, static: true, pose: {xyz: [4.05, 1.25, 0.4]}, shapes: [{box: [0.1, 2.6, 0.8], material: wall_paint}]}
  - {name: wall_north, static: true, pose: {xyz: [1.6, 2.55, 0.4]}, shapes: [{box: [3.2, 0.1, 0.8], material: wall_paint}]}
  - {name: hall_north, static: true, pose: {xyz: [0.0, 10.05, 0.6]}, shapes: [{box: [20.2, 0.1, 1.2], material: wall_paint}]}
  - {name: hall_south, static: true, pose: {xyz: [0.0, -10.05, 0.6]}, shapes: [{box: [20.2, 0.1, 1.2], material: wall_paint}]}
  - {name: hall_east, static: true, pose: {xyz: [10.05, 0.0, 0.6]}, shapes: [{box: [0.1, 20.0, 1.2], material: wall_paint}]}
  - {name: hall_west, static: true, pose: {xyz: [-10.05, 0.0, 0.6]}, shapes: [{box: [0.1, 20.0, 1.2], material: wall_paint}]}
  - {name: can_1, mass: 0.35, pose: {xyz: [1.6, 0.62, 0.0605]}, shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]}
  - {name: can_2, mass: 0.35, pose: {xyz: [2.5, 0.5, 0.0605]}, shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]}
  - {name: can_3, mass: 0.35, pose: {xyz: [3.3, 0.7, 0.0605]}, shapes: [{cylinder: {radius: 0.033, length: 0.12}, material: can_aluminium}]}
