# The demo's static scene, in base_link (the hexapod walks in place). Metres, radians.
scene:
  - {type: plane, point: [0, 0, -0.125], normal: [0, 0, 1]}     # ground under the feet
  - {type: box, centre: [4.0, 0, 1.0], size: [0.2, 8.0, 2.5]}    # walls of an 8 x 8 m room
  - {type: box, centre: [-4.0, 0, 1.0], size: [0.2, 8.0, 2.5]}
  - {type: box, centre: [0, 4.0, 1.0], size: [8.0, 0.2, 2.5]}
  - {type: box, centre: [0, -4.0, 1.0], size: [8.0, 0.2, 2.5]}
  - {type: box, centre: [1.5, 1.0, 0.2], size: [0.6, 0.6, 0.65], yaw: 0.4}   # crates
  - {type: box, centre: [-1.2, -1.6, 0.4], size: [0.5, 1.2, 1.05], yaw: -0.3}
  - {type: box, centre: [0.9, -1.4, 0.1], size: [0.3, 0.3, 0.45]}
  - {type: box, centre: [0.6, 0.45, 0.0], size: [0.15, 0.15, 0.25]}         # a small box near the robot
