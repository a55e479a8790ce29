# A cage open at the front only, as in MotionBenchMaker's cage scene: the hand reaches in through
# a window between a sill and a lintel. Metres, boxes by half extents.
name: cage
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
fixtures:
  cage:
    pose: {xyz: [0.15, 0.0, 0.0]}
    parts:
      - {name: back, box: [0.01, 0.27, 0.21], at: {xyz: [0.21, 0, 0.21]}}
      - {name: left, box: [0.21, 0.01, 0.21], at: {xyz: [0, -0.26, 0.21]}}
      - {name: right, box: [0.21, 0.01, 0.21], at: {xyz: [0, 0.26, 0.21]}}
      - {name: roof, box: [0.22, 0.27, 0.01], at: {xyz: [0, 0, 0.42]}}
      - {name: lintel, box: [0.01, 0.27, 0.04], at: {xyz: [-0.21, 0, 0.37]}}
      - {name: sill, box: [0.01, 0.27, 0.04], at: {xyz: [-0.21, 0, 0.04]}}
objects:
  block:
    mass: 0.1
    region: {x: [0.42, 0.45], y: [0.52, 0.55]}
    parts:
      - {box: [0.02, 0.02, 0.02], color: [0.2, 0.5, 0.8, 1]}
