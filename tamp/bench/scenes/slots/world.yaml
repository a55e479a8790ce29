# A wall with two narrow slots, one above the other: the hand reaches through one, then the
# other, or from the table in front through either. Metres, boxes by half extents.
name: slots
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
fixtures:
  wall:
    pose: {xyz: [0.12, 0.0, 0.0]}
    parts:
      - {name: bottom, box: [0.01, 0.5, 0.1], at: {xyz: [0, 0, 0.1]}}
      - {name: between, box: [0.01, 0.5, 0.08], at: {xyz: [0, 0, 0.42]}}
      - {name: top, box: [0.01, 0.5, 0.08], at: {xyz: [0, 0, 0.72]}}
      - {name: low_left, box: [0.01, 0.15, 0.07], at: {xyz: [0, -0.35, 0.27]}}
      - {name: low_right, box: [0.01, 0.15, 0.07], at: {xyz: [0, 0.35, 0.27]}}
      - {name: high_left, box: [0.01, 0.15, 0.07], at: {xyz: [0, -0.35, 0.57]}}
      # A post on the table between the two front targets.
      - {name: post, box: [0.03, 0.03, 0.2], at: {xyz: [-0.22, 0, 0.2]}}
      - {name: high_right, box: [0.01, 0.15, 0.07], at: {xyz: [0, 0.35, 0.57]}}
objects:
  block:
    mass: 0.1
    region: {x: [0.42, 0.45], y: [0.52, 0.55]}
    parts:
      - {box: [0.02, 0.02, 0.02], color: [0.2, 0.5, 0.8, 1]}
