# robosuite's ToolHang, rebuilt from boxes: a stand (base plate 12 x 14 cm, a post 16 cm tall
# whose top is a socket 1.2 cm wide), an L-shaped frame (an 18 cm bar that goes into the
# socket, a 9.5 cm arm, a 0.4 cm hook under the arm's end, all 0.75 cm thick) lying flat, and a
# wrench (a 16.5 x 1.75 x 1 cm handle with a ring of 2.1 cm inner and 3.5 cm outer diameter,
# 0.6 cm thick, at one end, as eight boxes) lying flat. Thicker than robosuite's: the Panda's
# finger pads must pinch the handle above the table.
name: tool_hang
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
table: {size: [0.8, 0.8], thickness: 0.05}
fixtures:
  stand:
    pose: {xyz: [0.05, 0.15, 0.0]}
    parts:
      - {name: base, box: [0.06, 0.07, 0.005], at: {xyz: [0, 0, 0.005]}, color: [0.4, 0.4, 0.45, 1]}
      - {name: post, box: [0.015, 0.015, 0.075], at: {xyz: [0, 0, 0.085]}, color: [0.4, 0.4, 0.45, 1]}
      # the socket: four walls around a 1.2 cm square hole, 4 cm deep, on the post (deep enough
      # to hold the frame within 7 degrees of upright)
      - {name: wall_py, box: [0.015, 0.0065, 0.02], at: {xyz: [0, 0.0125, 0.18]}, color: [0.4, 0.4, 0.45, 1]}
      - {name: wall_ny, box: [0.015, 0.0065, 0.02], at: {xyz: [0, -0.0125, 0.18]}, color: [0.4, 0.4, 0.45, 1]}
      - {name: wall_px, box: [0.0065, 0.006, 0.02], at: {xyz: [0.0125, 0, 0.18]}, color: [0.4, 0.4, 0.45, 1]}
      - {name: wall_nx, box: [0.0065, 0.006, 0.02], at: {xyz: [-0.0125, 0, 0.18]}, color: [0.4, 0.4, 0.45, 1]}
objects:
  frame:
    mass: 0.1
    # The frame's origin is the bottom end of its bar; the bar runs along +x, the arm along +y.
    region: {x: [-0.2, -0.1], y: [-0.2, -0.1], yaw: [-0.5, 0.5]}
    parts:
      - {name: bar, box: [0.09, 0.00375, 0.00375], at: {xyz: [0.09, 0, 0.00375]}, color: [0.2, 0.2, 0.2, 1]}
      - {name: arm, box: [0.00375, 0.0475, 0.00375], at: {xyz: [0.18, 0.0475, 0.00375]}, color: [0.2, 0.2, 0.2, 1]}
      - {name: hook, box: [0.004, 0.00375, 0.00375], at: {xyz: [0.176, 0.095, 0.00375]}, color: [0.2, 0.2, 0.2, 1]}
  tool:
    mass: 0.05
    # The tool's origin is the centre of its ring; the handle runs along +x.
    region: {x: [-0.05, 0.05], y: [-0.25, -0.15], yaw: [-0.5, 0.5]}
    parts:
      - {name: handle, box: [0.0825, 0.00875, 0.005], at: {xyz: [0.1, 0, 0.005]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0035, 0.0073, 0.003], at: {xyz: [0.014, 0, 0.003]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0035, 0.0073, 0.003], at: {xyz: [-0.014, 0, 0.003]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0073, 0.0035, 0.003], at: {xyz: [0, 0.014, 0.003]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0073, 0.0035, 0.003], at: {xyz: [0, -0.014, 0.003]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0035, 0.0073, 0.003], at: {xyz: [0.0099, 0.0099, 0.003], rpy: [0, 0, 0.7854]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0035, 0.0073, 0.003], at: {xyz: [-0.0099, -0.0099, 0.003], rpy: [0, 0, 0.7854]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0035, 0.0073, 0.003], at: {xyz: [0.0099, -0.0099, 0.003], rpy: [0, 0, -0.7854]}, color: [0.7, 0.7, 0.75, 1]}
      - {box: [0.0035, 0.0073, 0.003], at: {xyz: [-0.0099, 0.0099, 0.003], rpy: [0, 0, -0.7854]}, color: [0.7, 0.7, 0.75, 1]}
variants:
  broad:
    frame: {x: [-0.25, -0.05], y: [-0.28, -0.05], yaw: [-1.2, 1.2]}
    tool: {x: [-0.1, 0.12], y: [-0.3, -0.12], yaw: [-1.2, 1.2]}
