# Through the low slot (z 0.2-0.34) and the high one (z 0.5-0.64), the hand pointing in (+x);
# on the table in front of the wall, the hand pointing down.
targets:
  through_low: {x: [0.2, 0.26], y: [-0.08, 0.08], z: [0.25, 0.29], rpy: [0, 1.5708, 0], spin: [-0.2, 0.2]}
  through_high: {x: [0.2, 0.26], y: [-0.08, 0.08], z: [0.55, 0.59], rpy: [0, 1.5708, 0], spin: [-0.2, 0.2]}
  front_left: {x: [-0.15, -0.05], y: [-0.4, -0.25], z: [0.05, 0.12], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
  front_right: {x: [-0.15, -0.05], y: [0.25, 0.4], z: [0.05, 0.12], rpy: [3.1416, 0, 0], spin: [-1.5, 1.5]}
