# Where a query's ends put the grasp frame G: a box of positions (world frame, metres), G's
# roll-pitch-yaw (radians, fixed axes) and a spin range about G's approach axis z. A query joins
# two different targets. Here: inside each cubby, the hand pointing into the shelf (+x).
targets:
  low_left: {x: [0.13, 0.2], y: [-0.25, -0.14], z: [0.11, 0.16], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
  low_right: {x: [0.13, 0.2], y: [0.14, 0.25], z: [0.11, 0.16], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
  middle_left: {x: [0.13, 0.2], y: [-0.25, -0.14], z: [0.36, 0.41], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
  middle_right: {x: [0.13, 0.2], y: [0.14, 0.25], z: [0.36, 0.41], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
  high_left: {x: [0.13, 0.2], y: [-0.25, -0.14], z: [0.61, 0.66], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
  high_right: {x: [0.13, 0.2], y: [0.14, 0.25], z: [0.61, 0.66], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
