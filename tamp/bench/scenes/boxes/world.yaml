# Four open boxes with tall walls, two by two, as in MotionBenchMaker's box scene: every query
# lifts the hand out of one box and lowers it into another. Metres, boxes by half extents.
name: boxes
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
fixtures:
  near_left:
    pose: {xyz: [-0.1, -0.17, 0.0]}
    parts:
      - {name: front, box: [0.01, 0.15, 0.125], at: {xyz: [-0.14, 0, 0.125]}}
      - {name: back, box: [0.01, 0.15, 0.125], at: {xyz: [0.14, 0, 0.125]}}
      - {name: left, box: [0.15, 0.01, 0.125], at: {xyz: [0, -0.14, 0.125]}}
      - {name: right, box: [0.15, 0.01, 0.125], at: {xyz: [0, 0.14, 0.125]}}
  near_right:
    pose: {xyz: [-0.1, 0.17, 0.0]}
    parts:
      - {name: front, box: [0.01, 0.15, 0.125], at: {xyz: [-0.14, 0, 0.125]}}
      - {name: back, box: [0.01, 0.15, 0.125], at: {xyz: [0.14, 0, 0.125]}}
      - {name: left, box: [0.15, 0.01, 0.125], at: {xyz: [0, -0.14, 0.125]}}
      - {name: right, box: [0.15, 0.01, 0.125], at: {xyz: [0, 0.14, 0.125]}}
  far_left:
    pose: {xyz: [0.2, -0.17, 0.0]}
    parts:
      - {name: front, box: [0.01, 0.15, 0.125], at: {xyz: [-0.14, 0, 0.125]}}
      - {name: back, box: [0.01, 0.15, 0.125], at: {xyz: [0.14, 0, 0.125]}}
      - {name: left, box: [0.15, 0.01, 0.125], at: {xyz: [0, -0.14, 0.125]}}
      - {name: right, box: [0.15, 0.01, 0.125], at: {xyz: [0, 0.14, 0.125]}}
  far_right:
    pose: {xyz: [0.2, 0.17, 0.0]}
    parts:
      - {name: front, box: [0.01, 0.15, 0.125], at: {xyz: [-0.14, 0, 0.125]}}
      - {name: back, box: [0.01, 0.15, 0.125], at: {xyz: [0.14, 0, 0.125]}}
      - {name: left, box: [0.15, 0.01, 0.125], at: {xyz: [0, -0.14, 0.125]}}
      - {name: right, box: [0.15, 0.01, 0.125], at: {xyz: [0, 0.14, 0.125]}}
objects:
  block:
    mass: 0.1
    region: {x: [0.42, 0.45], y: [0.52, 0.55]}
    parts:
      - {box: [0.02, 0.02, 0.02], color: [0.2, 0.5, 0.8, 1]}
