# Coffee (mimicgen Coffee): put the pod into the machine's holder and close the lid.
name: coffee
description: insert the pod into the machine's holder and close the lid
goal: (and (Inserted pod machine insert-policy) (Closed machine close-policy))
facts: [(Inserts pod machine), (Lidded machine)]
objects:
  pod: {picked: true}
fluents:
  Closed: {joint: lid_joint, position: 0.0}
conditions:
  # docs/tasks.md: the pod within (r_holder - r_pod) = 5.2 mm of the holder's axis (2 cm in
  # front of the machine's origin) horizontally, its bottom above the holder's bottom (6.2 cm
  # up, less 2 mm) and its top (4.62 cm above its bottom) below the lid's bottom (15 cm up)
  pod_in_machine:
    position: {of: pod, relative_to: machine, at: [0.02, 0, 0], horizontal: 0.0052, z: [0.062, 0.1038]}
  lid_closed:
    joint: {of: machine, name: lid_joint, below: 0.2617993877991494}   # 15 degrees
  closed_on_pod: {all: [lid_closed, pod_in_machine]}
success: closed_on_pod
learned:
  insert:
    start:
      at: {xyz: [0.02, 0, 0.0641]}           # the pod's bottom in the holder's well
      height: [0.07, 0.09]
      radius: 0.003
      yaw_noise: 3.141592653589793           # the pod is round
    outcome: {xyz: [0.02, 0, 0.0641]}
    streams: {start: sample-pre-insert, outcome: predict-insertion}
    achieves: {(Inserted pod machine insert-policy): pod_in_machine}
  close:
    # Closing follows inserting, from wherever it ended: the two form one handoff section.
    start:
      at: {xyz: [0.085, 0, 0.03], rpy: [3.141592653589793, 0, 0]}   # above the lid's front edge
      link: lid
      height: [0.0, 0.02]
      hand: push                             # the fingers hang straight down and push the
      fixed_orientation: {rpy: [3.141592653589793, 0, 0]}   # open lid's back, across the machine
    streams: {start: sample-pre-close}
    achieves: {(Closed machine close-policy): closed_on_pod}
