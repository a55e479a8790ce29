# A low table on the table, as in MotionBenchMaker's table-under-pick scene: the hand reaches
# below its top, above it and beside it. Metres, boxes by half extents.
name: under_table
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
fixtures:
  low_table:
    pose: {xyz: [0.2, 0.0, 0.0]}
    parts:
      - {name: top, box: [0.2, 0.3, 0.015], at: {xyz: [0, 0, 0.3]}}
      - {name: leg_1, box: [0.02, 0.02, 0.1425], at: {xyz: [0.18, 0.28, 0.1425]}}
      - {name: leg_2, box: [0.02, 0.02, 0.1425], at: {xyz: [0.18, -0.28, 0.1425]}}
      - {name: leg_3, box: [0.02, 0.02, 0.1425], at: {xyz: [-0.18, 0.28, 0.1425]}}
      - {name: leg_4, box: [0.02, 0.02, 0.1425], at: {xyz: [-0.18, -0.28, 0.1425]}}
objects:
  block:
    mass: 0.1
    region: {x: [0.42, 0.45], y: [0.52, 0.55]}
    parts:
      - {box: [0.02, 0.02, 0.02], color: [0.2, 0.5, 0.8, 1]}
