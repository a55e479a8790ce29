# A cabinet whose drawer stands open towards the robot, and a square peg standing on the table:
# the peg goes into the drawer. Not one of the paper's tasks; written from the task folder
# interface alone (README, "A new task from a folder").
name: peg_in_drawer
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
table: {size: [0.8, 0.8], thickness: 0.05}
fixtures:
  cabinet:
    # The drawer slides out along the cabinet's -x axis, towards the robot; it starts 12 cm
    # out, its front compartment clear of the cabinet's top.
    pose: {xyz: [0.12, 0.12, 0.0]}
    links:
      shell:
        parts:
          - {box: [0.09, 0.08, 0.005], at: {xyz: [0, 0, 0.005]}, color: [0.35, 0.45, 0.55, 1]}
          - {box: [0.09, 0.08, 0.005], at: {xyz: [0, 0, 0.095]}, color: [0.35, 0.45, 0.55, 1]}
          - {box: [0.09, 0.005, 0.045], at: {xyz: [0, 0.075, 0.05]}, color: [0.35, 0.45, 0.55, 1]}
          - {box: [0.09, 0.005, 0.045], at: {xyz: [0, -0.075, 0.05]}, color: [0.35, 0.45, 0.55, 1]}
          - {box: [0.005, 0.08, 0.045], at: {xyz: [0.085, 0, 0.05]}, color: [0.35, 0.45, 0.55, 1]}
      drawer:
        parent: shell
        joint: {type: prismatic, axis: [-1, 0, 0], origin: {xyz: [0, 0, 0.012]}, range: [0.0, 0.14], initial: 0.12}
        parts:
          - {name: floor, box: [0.075, 0.065, 0.002], color: [0.6, 0.7, 0.8, 1]}
          - {box: [0.075, 0.003, 0.012], at: {xyz: [0, 0.062, 0.012]}, color: [0.6, 0.7, 0.8, 1]}
          - {box: [0.075, 0.003, 0.012], at: {xyz: [0, -0.062, 0.012]}, color: [0.6, 0.7, 0.8, 1]}
          - {box: [0.003, 0.065, 0.012], at: {xyz: [0.072, 0, 0.012]}, color: [0.6, 0.7, 0.8, 1]}
          - {name: front, box: [0.003, 0.068, 0.03], at: {xyz: [-0.078, 0, 0.03]}, color: [0.6, 0.7, 0.8, 1]}
objects:
  peg:
    mass: 0.08
    # The peg's frame is the centre of its bottom face.
    region: {x: [-0.12, -0.05], y: [-0.22, -0.14], yaw: [-3.1416, 3.1416]}
    parts:
      - {name: body, box: [0.011, 0.011, 0.04], at: {xyz: [0, 0, 0.04]}, color: [0.85, 0.35, 0.2, 1]}
variants:
  broad:
    peg: {x: [-0.18, 0.0], y: [-0.28, -0.1], yaw: [-3.1416, 3.1416]}
