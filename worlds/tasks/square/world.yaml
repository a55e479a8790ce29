# robosuite's NutAssembly with the square nut only. The table top is z = 0; the robot stands at
# the table's edge. Sizes from docs/tasks.md (metres; boxes by half extents).
name: square
robot:
  # robosuite mounts the Panda on a pedestal 0.56 m behind the table centre; ours stands on
  # the table plane, 6 cm closer, to keep the far peg in reach with the hand pointing down.
  base: {xyz: [-0.5, 0.0, 0.0]}
table: {size: [0.8, 0.8], thickness: 0.05}
fixtures:
  peg:
    pose: {xyz: [0.23, 0.1, 0.1]}
    parts:
      - {name: peg, box: [0.016, 0.016, 0.1], color: [0.55, 0.55, 0.6, 1]}
objects:
  nut:
    mass: 0.05
    # The nut's frame is the centre of its square hole, halfway up its walls.
    region: {x: [-0.115, -0.11], y: [0.11, 0.225], yaw: [-3.1416, 3.1416]}
    parts:
      - {box: [0.0105, 0.04375, 0.01], at: {xyz: [0.03325, 0, 0]}, color: [0.8, 0.55, 0.15, 1]}
      - {box: [0.0105, 0.04375, 0.01], at: {xyz: [-0.03325, 0, 0]}, color: [0.8, 0.55, 0.15, 1]}
      - {box: [0.04375, 0.0105, 0.01], at: {xyz: [0, 0.03325, 0]}, color: [0.8, 0.55, 0.15, 1]}
      - {box: [0.04375, 0.0105, 0.01], at: {xyz: [0, -0.03325, 0]}, color: [0.8, 0.55, 0.15, 1]}
      - {name: handle, box: [0.02525, 0.015875, 0.01], at: {xyz: [0.054, 0, 0]}, color: [0.8, 0.4, 0.1, 1]}
variants:
  broad:
    nut: {x: [-0.25, 0.0], y: [-0.25, 0.25], yaw: [-3.1416, 3.1416]}
