# mimicgen's CoffeePreparation, rebuilt from boxes: the Coffee machine (lid closed), a mug, and a
# cabinet whose drawer (opening towards the robot) holds the pod.
name: coffee_preparation
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
table: {size: [0.8, 0.9], thickness: 0.05}
fixtures:
  machine:
    pose: {xyz: [0.05, -0.15, 0.0], rpy: [0, 0, -0.5236]}
    links:
      body:
        parts:
          - {name: base, box: [0.13, 0.08, 0.01], at: {xyz: [0.03, 0, 0.01]}, color: [0.15, 0.15, 0.18, 1]}
          - {name: column, box: [0.03, 0.07, 0.065], at: {xyz: [-0.06, 0, 0.085]}, color: [0.15, 0.15, 0.18, 1]}
          - {name: stem, box: [0.015, 0.015, 0.02], at: {xyz: [0.02, 0, 0.04]}, color: [0.3, 0.3, 0.3, 1]}
          - {name: holder_bottom, box: [0.0295, 0.0295, 0.002], at: {xyz: [0.02, 0, 0.062]}, color: [0.5, 0.5, 0.55, 1]}
          - {box: [0.0295, 0.001, 0.028], at: {xyz: [0.02, 0.0285, 0.092]}, color: [0.5, 0.5, 0.55, 1]}
          - {box: [0.0295, 0.001, 0.028], at: {xyz: [0.02, -0.0285, 0.092]}, color: [0.5, 0.5, 0.55, 1]}
          - {box: [0.001, 0.0275, 0.028], at: {xyz: [0.0485, 0, 0.092]}, color: [0.5, 0.5, 0.55, 1]}
          - {box: [0.001, 0.0275, 0.028], at: {xyz: [-0.0085, 0, 0.092]}, color: [0.5, 0.5, 0.55, 1]}
      lid:
        parent: body
        joint: {type: revolute, axis: [0, -1, 0], origin: {xyz: [-0.03, 0, 0.15]}, range: [0.0, 2.0], initial: 0.0}
        parts:
          - {name: lid, box: [0.05, 0.045, 0.005], at: {xyz: [0.05, 0, 0.005]}, color: [0.6, 0.15, 0.1, 1]}
  cabinet:
    # The drawer slides out along the cabinet's -x axis, towards the robot, up to 16 cm.
    pose: {xyz: [0.05, 0.25, 0.0]}
    links:
      shell:
        parts:
          - {box: [0.09, 0.08, 0.005], at: {xyz: [0, 0, 0.005]}, color: [0.55, 0.4, 0.25, 1]}
          - {box: [0.09, 0.08, 0.005], at: {xyz: [0, 0, 0.095]}, color: [0.55, 0.4, 0.25, 1]}
          - {box: [0.09, 0.005, 0.045], at: {xyz: [0, 0.075, 0.05]}, color: [0.55, 0.4, 0.25, 1]}
          - {box: [0.09, 0.005, 0.045], at: {xyz: [0, -0.075, 0.05]}, color: [0.55, 0.4, 0.25, 1]}
          - {box: [0.005, 0.08, 0.045], at: {xyz: [0.085, 0, 0.05]}, color: [0.55, 0.4, 0.25, 1]}
      drawer:
        parent: shell
        joint: {type: prismatic, axis: [-1, 0, 0], origin: {xyz: [0, 0, 0.012]}, range: [0.0, 0.16], initial: 0.0}
        # a rubbery knob: the fingers pull it by friction alone, and at Bullet's 0.5 it slipped
        # through them after a few centimetres
        friction: 2.0
        parts:
          - {name: floor, box: [0.075, 0.065, 0.002], at: {xyz: [0, 0, 0.0]}, color: [0.7, 0.55, 0.35, 1]}
          # low walls, a tray: the fingers closing on the pod pass over them
          - {box: [0.075, 0.003, 0.009], at: {xyz: [0, 0.062, 0.009]}, color: [0.7, 0.55, 0.35, 1]}
          - {box: [0.075, 0.003, 0.009], at: {xyz: [0, -0.062, 0.009]}, color: [0.7, 0.55, 0.35, 1]}
          - {box: [0.003, 0.065, 0.009], at: {xyz: [0.072, 0, 0.009]}, color: [0.7, 0.55, 0.35, 1]}
          # the pod's compartment: without it the pod slid 5 cm back as the drawer was pulled,
          # to under the cabinet's top, where no grasp of it was free
          - {name: divider, box: [0.003, 0.065, 0.009], at: {xyz: [0.033, 0, 0.009]}, color: [0.7, 0.55, 0.35, 1]}
          - {name: front, box: [0.003, 0.07, 0.035], at: {xyz: [-0.084, 0, 0.035]}, color: [0.7, 0.55, 0.35, 1]}
          - {name: knob, box: [0.01, 0.02, 0.006], at: {xyz: [-0.097, 0, 0.045]}, color: [0.3, 0.3, 0.3, 1]}
objects:
  mug:
    mass: 0.15
    region: {x: [-0.2, -0.12], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
    parts:
      - {name: body, cylinder: [0.03, 0.045], at: {xyz: [0, 0, 0.045]}, color: [0.85, 0.85, 0.8, 1]}
      - {name: handle, box: [0.012, 0.004, 0.025], at: {xyz: [0.04, 0, 0.05]}, color: [0.85, 0.85, 0.8, 1]}
  pod:
    mass: 0.02
    # Near the front of the closed drawer (the floor's top is at z = 0.014): opened 16 cm, the
    # drawer brings it out from under the cabinet's top with room for the fingers around it.
    region: {x: [0.025, 0.035], y: [0.245, 0.255], yaw: [-3.1416, 3.1416], z: 0.014}
    parts:
      - {cylinder: [0.0243, 0.0231], at: {xyz: [0, 0, 0.0231]}, color: [0.45, 0.3, 0.15, 1]}
variants:
  broad:
    mug: {x: [-0.25, -0.08], y: [-0.12, 0.1], yaw: [-3.1416, 3.1416]}
    pod: {x: [0.022, 0.038], y: [0.24, 0.26], yaw: [-3.1416, 3.1416], z: 0.014}
