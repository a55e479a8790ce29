# Under the low table's top (the hand pointing in, +x), above it and beside it on either side
# (the hand pointing down).
targets:
  under: {x: [0.1, 0.2], y: [-0.15, 0.15], z: [0.1, 0.17], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
  above: {x: [0.1, 0.3], y: [-0.2, 0.2], z: [0.4, 0.46], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
  left: {x: [0.0, 0.2], y: [-0.52, -0.42], z: [0.06, 0.12], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
  right: {x: [0.0, 0.2], y: [0.42, 0.52], z: [0.06, 0.12], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
