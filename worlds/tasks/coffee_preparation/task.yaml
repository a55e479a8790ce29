# Coffee Preparation (mimicgen CoffeePreparation): the mug onto the machine, the lid open, the
# drawer open, the pod in from the drawer, the lid closed.
name: coffee_preparation
description: place the mug on the machine and open the lid, open the drawer, insert the pod, close the lid
goal: >-
  (and (Stacked mug machine place-policy) (DrawerOpen cabinet drawer-policy)
  (Inserted pod machine insert-policy) (Closed machine close-policy))
facts: [(Stacks mug machine), (Lidded machine), (Inserts pod machine), (Drawer cabinet), (InDrawer pod cabinet)]
objects:
  mug: {grasp_part: body, picked: true}
fluents:
  LidOpen: {joint: lid_joint, position: 1.7}
  Closed: {joint: lid_joint, position: 0.0}
  DrawerOpen: {joint: drawer_joint, position: 0.16}
conditions:
  mug_placed:                                # upright on the machine's base, before the holder
    all:
      - upright: {of: mug, relative_to: machine, within: 15}
      - position: {of: mug, relative_to: machine, at: [0.11, 0, 0], horizontal: 0.03}
  # Open enough for the pod to pass: at 60 degrees, where the skill used to stop, the lid still
  # leaned over the holder and no pre-insertion configuration was free.
  lid_open:
    joint: {of: machine, name: lid_joint, above: 1.3962634015954636}   # 80 degrees
  # Out far enough to pick the pod from above (the drawer's full 16 cm, world.yaml): at 10 cm,
  # where the skill used to stop, and at 14.8, every grasp met the cabinet's top.
  drawer_open:
    joint: {of: cabinet, name: drawer_joint, above: 0.155}
  pod_in_machine:                            # as Coffee's
    position: {of: pod, relative_to: machine, at: [0.02, 0, 0], horizontal: 0.0052, z: [0.062, 0.1038]}
  lid_closed:
    joint: {of: machine, name: lid_joint, below: 0.2617993877991494}   # 15 degrees
  closed_on_pod: {all: [lid_closed, pod_in_machine]}
  # docs/tasks.md: Coffee's success (lid closed, pod in the holder) and the mug placed
  prepared: {all: [lid_closed, pod_in_machine, mug_placed]}
success: prepared
learned:
  place-on:
    start: {at: {xyz: [0.11, 0, 0.0201]}, height: [0.02, 0.04], radius: 0.005, yaw_noise: 3.141592653589793}
    outcome: {xyz: [0.11, 0, 0.0201]}       # on the machine's base, in front of the holder
    streams: {start: sample-pre-place, outcome: predict-placing}
    achieves: {(Stacked mug machine place-policy): mug_placed}
  open-lid:
    # The hand pinches the closed lid's side edge near the front, pointing across the lid, the
    # fingers above and below the plate; the lid turns about its y axis, so the hand rolls about
    # its own axis as it lifts (from above the fingers found nothing to hold).
    start:
      at: {xyz: [0.085, 0.04, 0.005], rpy: [1.5707963267948966, 0, 0]}
      link: lid
      height: [0.0, 0.002]
      radius: 0.002
      hand: pinch
    streams: {start: sample-pre-open-lid}
    achieves: {(LidOpen machine open-policy): lid_open}
  open-drawer:
    # The knob, approached from the front: the grasp frame 5 mm out from the knob's middle (at
    # the middle a finger met the drawer beside the knob in Bullet), the section starting 1 cm
    # further out (docs/experiments.md, coffee-prep-8).
    start:
      at: {xyz: [-0.102, 0, 0.045], rpy: [0, 1.5707963267948966, 0]}
      link: drawer
      height: [0.0, 0.005]
      radius: 0.002
      hand: pinch
      standoff: 0.01
    streams: {start: sample-pre-open-drawer}
    achieves: {(DrawerOpen cabinet drawer-policy): drawer_open}
  insert:
    start: {at: {xyz: [0.02, 0, 0.0641]}, height: [0.07, 0.09], radius: 0.003, yaw_noise: 3.141592653589793}
    outcome: {xyz: [0.02, 0, 0.0641]}
    streams: {start: sample-pre-insert, outcome: predict-insertion}
    achieves: {(Inserted pod machine insert-policy): pod_in_machine}
  close:
    start:
      at: {xyz: [0.085, 0, 0.03], rpy: [3.141592653589793, 0, 0]}
      link: lid
      height: [0.0, 0.02]
      hand: push
      fixed_orientation: {rpy: [3.141592653589793, 0, 0]}
    streams: {start: sample-pre-close}
    achieves: {(Closed machine close-policy): closed_on_pod}
