# Square (robosuite NutAssembly, square nut only): pick the nut by its handle, put it on the peg.
name: square
description: pick the square nut by its handle and insert it onto the peg
goal: (Inserted nut peg insert-policy)
facts: [(Peg peg)]
objects:
  nut: {grasp_part: handle, picked: true}
conditions:
  # docs/tasks.md: the nut's centre within 3 cm of the peg in x and in y, and below table + 0.05
  nut_on_peg:
    all:
      - position: {of: nut, relative_to: peg, axes: world, x: [-0.03, 0.03], y: [-0.03, 0.03]}
      - position: {of: nut, z: [null, 0.05]}
success: nut_on_peg
learned:
  insert:
    start:
      at: {xyz: [0, 0, 0.1]}                # the peg's top (the peg's centre is 0.1 below it)
      height: [0.02, 0.04]
      yaws: [3.141592653589793]             # the handle towards the robot
    outcome: {xyz: [0, 0, -0.0899], wxyz: [0, 0, 0, 1]}   # on the table around the peg
    streams: {start: sample-pre-insert, outcome: predict-insertion}
    achieves: {(Inserted nut peg insert-policy): nut_on_peg}
