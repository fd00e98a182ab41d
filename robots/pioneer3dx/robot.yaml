# Pioneer 3-DX with the nodding LMS and the stereo pair (format: docs/worlds.md).
name: pioneer3dx
urdf: urdf/pioneer3dx.urdf
materials:
  # Keys match the URDF material names; they give the parts physics and
  # laser properties that URDF has no words for.
  pioneer_red: {rgba: [0.72, 0.08, 0.06, 1], reflectivity: 0.5, friction: 0.3}
  rubber: {rgba: [0.08, 0.08, 0.08, 1], reflectivity: 0.1, friction: 0.9}
  aluminium: {rgba: [0.75, 0.75, 0.78, 1], reflectivity: 0.8, round_metal: true, friction: 0.3}
  sick_blue: {rgba: [0.12, 0.30, 0.62, 1], reflectivity: 0.4, friction: 0.3}
  camera_black: {rgba: [0.1, 0.1, 0.12, 1], reflectivity: 0.05, friction: 0.3}
drive:
  left_wheel_joint: left_wheel_joint
  right_wheel_joint: right_wheel_joint
  wheel_radius: 0.0975     # m
  wheel_separation: 0.33   # m
  max_linear_speed: 1.2    # m/s (Pioneer 3-DX data sheet)
  max_angular_speed: 5.24  # rad/s (300 deg/s)
  max_linear_accel: 1.0    # m/s^2
  max_angular_accel: 4.0   # rad/s^2
  # The controller's watchdog (ARCOS's WatchDog setting, 2 s by default):
  # with no command from the host for this long the base brakes to a stop.
  command_timeout: 2.0     # s
