# Inside the cage (the hand pointing in, +x), beside it on either side and on its roof (the hand
# pointing down).
targets:
  inside: {x: [0.1, 0.2], y: [-0.1, 0.1], z: [0.17, 0.25], rpy: [0, 1.5708, 0], spin: [-0.3, 0.3]}
  left: {x: [0.0, 0.2], y: [-0.5, -0.42], z: [0.1, 0.2], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
  right: {x: [0.0, 0.2], y: [0.42, 0.5], z: [0.1, 0.2], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
  roof: {x: [0.05, 0.25], y: [-0.15, 0.15], z: [0.54, 0.6], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
