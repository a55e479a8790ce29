# A bookshelf of six cubbies (two columns, three rows) in front of the Panda, as in
# MotionBenchMaker's bookshelf scenes. The table top is z = 0; metres, boxes by half extents.
name: bookshelf
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
fixtures:
  shelf:
    pose: {xyz: [0.2, 0.0, 0.0]}
    parts:
      - {name: back, box: [0.01, 0.4, 0.385], at: {xyz: [0.16, 0, 0.385]}}
      - {name: left, box: [0.15, 0.01, 0.385], at: {xyz: [0, -0.39, 0.385]}}
      - {name: right, box: [0.15, 0.01, 0.385], at: {xyz: [0, 0.39, 0.385]}}
      - {name: divider, box: [0.15, 0.01, 0.385], at: {xyz: [0, 0, 0.385]}}
      - {name: bottom, box: [0.15, 0.4, 0.01], at: {xyz: [0, 0, 0.01]}}
      - {name: lower, box: [0.15, 0.4, 0.01], at: {xyz: [0, 0, 0.26]}}
      - {name: upper, box: [0.15, 0.4, 0.01], at: {xyz: [0, 0, 0.51]}}
      - {name: top, box: [0.15, 0.4, 0.01], at: {xyz: [0, 0, 0.76]}}
objects:
  # What holding queries carry (from the hand); it waits in a corner of the table.
  block:
    mass: 0.1
    region: {x: [0.42, 0.45], y: [0.52, 0.55]}
    parts:
      - {box: [0.02, 0.02, 0.02], color: [0.2, 0.5, 0.8, 1]}
