# Three Piece (mimicgen ThreePieceAssembly): piece 1 into the base's hole, then piece 2 on it.
name: three_piece
description: insert piece 1 into the base's hole, then stack piece 2 on it
goal: (and (Inserted piece_1 base insert-policy) (Stacked piece_2 piece_1 stack-policy))
facts: [(Inserts piece_1 base), (Stacks piece_2 piece_1)]
objects:
  piece_1: {grasp_part: top, picked: true}
  piece_2: {picked: true}
conditions:
  # docs/tasks.md: piece 1 within 2 cm of the base in xy and not grasped; piece 2 within 2 cm of
  # piece 1 in xy, |z - (base_z + 4 * 0.02)| < 2 cm, and not grasped
  piece_1_inserted:
    all:
      - position: {of: piece_1, relative_to: base, axes: world, x: [-0.02, 0.02], y: [-0.02, 0.02]}
      - not: {grasped: {of: piece_1}}
  assembled:
    all:
      - piece_1_inserted
      - position: {of: piece_2, relative_to: piece_1, axes: world, x: [-0.02, 0.02], y: [-0.02, 0.02]}
      - position: {of: piece_2, relative_to: base, axes: world, z: [0.06, 0.10]}
      - not: {grasped: {of: piece_2}}
success: assembled
learned:
  insert:
    start: {at: {xyz: [0, 0, 0.0001]}, height: [0.045, 0.06], symmetry: 4}
    outcome: {xyz: [0, 0, 0.0001]}          # standing on the table in the base's hole
    streams: {start: sample-pre-insert, outcome: predict-insertion}
    achieves: {(Inserted piece_1 base insert-policy): piece_1_inserted}
  place-on:
    start: {at: {xyz: [0, 0, 0.0681]}, height: [0.02, 0.04], symmetry: 4}
    outcome: {xyz: [0, 0, 0.0681]}          # across the top of piece 1, in its frame
    streams: {start: sample-pre-stack, outcome: predict-stacking}
    achieves: {(Stacked piece_2 piece_1 stack-policy): assembled}
