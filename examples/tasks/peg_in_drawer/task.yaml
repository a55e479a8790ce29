# Put a peg into an open drawer: pick it from the table, carry it over the drawer, and stow it
# (the learned action: lower it in, let go).
name: peg_in_drawer
description: pick the peg and stow it in the open drawer
goal: (Stowed peg cabinet stow-policy)
facts: [(Receptacle cabinet)]
# This domain names its actions and predicates its own way; these say which is which.
classical: {move: go, move_holding: carry, pick: take, place: put-down}
predicates:
  at_conf: ArmAt
  conf: Config
  can_move: Idle
  pose: PoseOf
  at_pose: Located
  hand_empty: Free
  grasp: GripOf
  at_grasp: Gripped
  movable: Loose
  placement: SetDown
  unknown_conf: qhat
  object_type: thing
  conf_type: config
  grasp_type: grip
streams: {grips: grasp, reach: pick, transit: free-motion, transfer: holding-motion}
objects:
  peg: {grasp_part: body, picked: true}
conditions:
  # In the drawer's front part (its floor spans x -7.5..7.5 cm, y -6.5..6.5 cm of the drawer's
  # frame; the peg's frame is its bottom face's centre), down on the floor, and let go of.
  in_drawer:
    all:
      - position: {of: peg, relative_to: cabinet, link: drawer, x: [-0.07, 0.065], y: [-0.055, 0.055], z: [null, 0.03]}
      - not: {grasped: {of: peg}}
success: in_drawer
learned:
  stow:
    start:
      at: {xyz: [-0.03, 0, 0.0021]}          # on the drawer's floor, 3 cm in from the front
      link: drawer
      height: [0.04, 0.06]
      radius: 0.005
      symmetry: 4                             # a square peg goes in any quarter turn
    outcome: {xyz: [-0.03, 0, 0.0021]}
    streams: {start: above-drawer, outcome: landing}
    achieves: {(Stowed peg cabinet stow-policy): in_drawer}
