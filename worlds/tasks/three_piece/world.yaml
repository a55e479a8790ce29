# mimicgen's ThreePieceAssembly, rebuilt from cubes: the base is a 5 x 5 plate of cubes
# (half-size 0.019) missing its centre cube; piece 1 (cubes of half-size 0.017) goes into the
# base's hole; piece 2 (cubes of half-size 0.02) goes on top of piece 1. mimicgen's pieces fill
# more of their 3 x 3 x 3 cells; ours keep to what the Panda's 8 cm fingers can grasp. Frames are
# at the centre of each piece's bottom.
name: three_piece
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
table: {size: [0.8, 0.8], thickness: 0.05}
objects:
  base:
    mass: 0.5
    region: {x: [0.0, 0.04], y: [-0.04, 0.0], yaw: [-0.2, 0.2]}
    parts:
      # four slabs around the centre cube's hole (0.038 square)
      - {box: [0.095, 0.038, 0.019], at: {xyz: [0, 0.057, 0.019]}, color: [0.3, 0.3, 0.35, 1]}
      - {box: [0.095, 0.038, 0.019], at: {xyz: [0, -0.057, 0.019]}, color: [0.3, 0.3, 0.35, 1]}
      - {box: [0.038, 0.019, 0.019], at: {xyz: [0.057, 0, 0.019]}, color: [0.3, 0.3, 0.35, 1]}
      - {box: [0.038, 0.019, 0.019], at: {xyz: [-0.057, 0, 0.019]}, color: [0.3, 0.3, 0.35, 1]}
  piece_1:
    mass: 0.05
    # A column of two cubes: the bottom one goes into the base's hole.
    region: {x: [-0.15, -0.05], y: [0.15, 0.25], yaw: [-3.1416, 3.1416]}
    parts:
      - {name: top, box: [0.017, 0.017, 0.017], at: {xyz: [0, 0, 0.051]}, color: [0.2, 0.5, 0.8, 1]}
      - {name: peg, box: [0.017, 0.017, 0.017], at: {xyz: [0, 0, 0.017]}, color: [0.2, 0.5, 0.8, 1]}
  piece_2:
    mass: 0.05
    # Two cubes side by side, to lie across the top of piece 1: one box, so that grasps are
    # sampled along the whole bar (per cube, half of them put a finger into the other cube).
    # At least 5 cm from the base's edge: inserting piece 1 can shove the base 4 cm, and a
    # piece 2 left 1.5 cm from it had no top grasp whose fingers cleared it.
    region: {x: [-0.15, -0.05], y: [-0.28, -0.19], yaw: [-3.1416, 3.1416]}
    parts:
      - {box: [0.04, 0.02, 0.02], at: {xyz: [0, 0, 0.02]}, color: [0.85, 0.3, 0.25, 1]}
variants:
  broad:
    base: {x: [-0.05, 0.1], y: [-0.1, 0.05], yaw: [-0.8, 0.8]}
    piece_1: {x: [-0.25, 0.0], y: [0.12, 0.3], yaw: [-3.1416, 3.1416]}
    piece_2: {x: [-0.25, 0.0], y: [-0.3, -0.12], yaw: [-3.1416, 3.1416]}
