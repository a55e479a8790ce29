# mimicgen's Coffee, rebuilt from boxes: a machine (a base, a column behind a raised pod holder
# of half-size 0.0295 x 0.0295 x 0.028 with 2 mm walls round a 0.055 square well, a lid hinged
# on the column)
# and a pod (a cylinder of radius 0.0243 and half height 0.0231). D0 layout: the machine at
# (0, -0.1) turned -30 degrees, the pod in x [-0.13, -0.07], y [0.17, 0.23]; the lid starts open.
name: coffee
robot:
  base: {xyz: [-0.5, 0.0, 0.0]}
table: {size: [0.8, 0.8], thickness: 0.05}
fixtures:
  machine:
    pose: {xyz: [0.0, -0.1, 0.0], rpy: [0, 0, -0.5236]}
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
        joint: {type: revolute, axis: [0, -1, 0], origin: {xyz: [-0.03, 0, 0.15]}, range: [0.0, 2.2], initial: 2.0}
        parts:
          - {name: lid, box: [0.05, 0.045, 0.005], at: {xyz: [0.05, 0, 0.005]}, color: [0.6, 0.15, 0.1, 1]}
objects:
  pod:
    mass: 0.02
    # The pod's frame is the centre of its bottom.
    region: {x: [-0.13, -0.07], y: [0.17, 0.23], yaw: [-3.1416, 3.1416]}
    parts:
      - {cylinder: [0.0243, 0.0231], at: {xyz: [0, 0, 0.0231]}, color: [0.45, 0.3, 0.15, 1]}
variants:
  broad:
    pod: {x: [-0.2, 0.0], y: [0.1, 0.3], yaw: [-3.1416, 3.1416]}
