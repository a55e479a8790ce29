# Tool Hang (robosuite ToolHang): insert the frame into the stand, then hang the tool on its arm.
name: tool_hang
description: insert the frame into the stand, then hang the tool on the frame's arm
goal: (and (Inserted frame stand insert-policy) (Hung tool frame hang-policy))
facts: [(Inserts frame stand), (Hangs tool frame)]
steps: {default: 100, broad: 200}
objects:
  # Held near their centres of mass (docs/experiments.md, grasp-lever): the frame within 3 cm
  # of its centre (12.3 cm up the bar: nearer the bar's end it pivoted between the fingers on
  # the way to the stand), the tool within 3.5 cm (8.5 cm out from the ring's centre).
  frame: {grasp_part: bar, grasp_lever: 0.03, picked: true}
  tool: {grasp_part: handle, grasp_lever: 0.035, picked: true}
conditions:
  stand_upright:
    upright: {of: stand, within: 10}
  # The frame's end down in the socket: within 1 cm of its floor (3 of its 4 cm hold it) and
  # 6 mm of its axis (the frame's origin is on the bar's face, 3.75 mm off the bar's axis).
  # The success test allows docs/tasks.md's 5 cm, which a frame resting on the rim also met.
  frame_seated:
    all:
      - stand_upright
      - position: {of: frame, relative_to: stand, at: [0, 0, 0.162], x: [-0.006, 0.006], y: [-0.006, 0.006], z: [-0.01, 0.01]}
  # What a replan takes as inserted: 2.5 cm up (a tool left on the arm by a failed hang tilts
  # the frame and lifts its end 1.2-1.5 cm; the rim, 3.8 cm up, stays out), 2 mm more off axis.
  frame_in_socket:
    all:
      - stand_upright
      - position: {of: frame, relative_to: stand, at: [0, 0, 0.162], x: [-0.008, 0.008], y: [-0.008, 0.008], z: [-0.025, 0.025]}
  # docs/tasks.md, as robosuite tests it: the stand tilted less than 10 degrees; the frame's end
  # within 5 cm of the stand base (the socket 16.2 cm up); its bar between the socket's walls;
  # the tool not touching the gripper, its hole touching the frame, on the arm.
  hung:
    all:
      - stand_upright
      - position: {of: frame, relative_to: stand, distance: 0.212}
      - hook: bar_between_walls
      - not: {grasped: {of: tool}}
      - touching: {between: [tool, frame]}
      - hook: tool_on_arm
success: hung
learned:
  insert:
    # The frame in the stand's frame once inserted: its bar's end in the socket, the bar upright
    # (the frame's x axis up, its z axis to the stand's -x), the arm along the stand's y axis.
    start:
      at: {xyz: [0.00375, 0, 0.162], wxyz: [0.7071067811865476, 0, -0.7071067811865475, 0]}
      height: [0.045, 0.06]
      radius: 0.003
    outcome: {xyz: [0.00375, 0, 0.162], wxyz: [0.7071067811865476, 0, -0.7071067811865475, 0]}
    streams: {start: sample-pre-insert, outcome: predict-insertion}
    achieves: {(Inserted frame stand insert-policy): frame_seated}
    keeps: {(Inserted frame stand insert-policy): frame_in_socket}
  hang:
    # The tool just beyond the arm's tip, its ring lined up with the arm; it ends 60 % of the
    # way out, its ring's axis along the arm, its handle hanging down.
    start:
      at: {xyz: [0.1775, 0.13, 0.00375], wxyz: [0, 0, 0.7071067811865475, 0.7071067811865476]}
      height: [0.0, 0.01]
      radius: 0.003
      yaw_noise: 0.02
    outcome: {xyz: [0.1775, 0.057, 0.00375], wxyz: [0, 0, 0.7071067811865475, 0.7071067811865476]}
    streams: {start: sample-pre-hang, outcome: predict-hanging}
    achieves: {(Hung tool frame hang-policy): hung}
