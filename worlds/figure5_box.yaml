# The second paper's Figure 5 experiment: a box to look behind, with a bar
# protruding on its right at 0.45 m - above the level laser's plane
# (0.357 m) and below the robot's top - held by a thin post. Only the stereo
# pair sees the bar, so the robot must go round by the free left side.
name: figure5_box
materials:
  grey: {rgba: [0.55, 0.55, 0.55, 1], reflectivity: 0.5, friction: 0.6}
  cardboard: {rgba: [0.72, 0.55, 0.35, 1], reflectivity: 0.5, friction: 0.6}
  steel: {rgba: [0.35, 0.38, 0.42, 1], reflectivity: 0.5, friction: 0.5}
floor: {size: [20, 20], center: [0, 0], material: grey}
bodies:
  - {name: target, static: true, pose: {xyz: [1.6, 0.0, 0.2]}, shapes: [{box: [0.3, 0.3, 0.4], material: cardboard}]}
  - {name: bar, static: true, pose: {xyz: [1.6, -0.55, 0.45]}, shapes: [{box: [0.06, 0.8, 0.05], material: steel}]}
  - {name: bar_post, static: true, pose: {xyz: [1.6, -0.93, 0.2]}, shapes: [{box: [0.04, 0.04, 0.4], material: steel}]}
