; Coffee Preparation (mimicgen CoffeePreparation): put the mug on the machine and open the lid
; (the paper's section 1; two here, TAMP moving the hand from the mug to the lid), open the
; drawer (section 2), pick the pod out of it, insert it and close the lid (section 3). The
; placing, opening, inserting and closing are learned.
(define (domain coffee_preparation)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions :equality)
  (:types obj pose grasp conf traj policy)
  (:constants qhat - conf place-policy open-policy drawer-policy insert-policy close-policy - policy)
  (:predicates
    ; certified by streams
    (Pose ?o - obj ?p - pose) (Grasp ?o - obj ?g - grasp) (Conf ?q - conf) (Traj ?t - traj)
    (Kin ?q - conf ?t - traj ?o - obj ?g - grasp ?p - pose)
    (FreeMotion ?q1 - conf ?t - traj ?q2 - conf)
    (HoldingMotion ?q1 - conf ?t - traj ?q2 - conf ?o - obj ?g - grasp)
    ; static
    (Movable ?o - obj) (Placement ?o - obj ?p - pose)
    ; fluent
    (AtConf ?q - conf) (HandEmpty) (CanMove) (AtPose ?o - obj ?p - pose) (AtGrasp ?o - obj ?g - grasp)
    (PreStack ?o - obj ?g - grasp ?q - conf ?h - obj ?ph - pose ?pi - policy)
    (Stacking ?o - obj ?h - obj ?ph - pose ?p - pose) (Stacks ?o - obj ?h - obj)
    (Stacked ?o - obj ?h - obj ?pi - policy)
    (PreInsert ?o - obj ?g - grasp ?q - conf ?h - obj ?ph - pose ?pi - policy)
    (Insertion ?o - obj ?h - obj ?ph - pose ?p - pose) (Inserts ?o - obj ?h - obj)
    (Inserted ?o - obj ?h - obj ?pi - policy)
    (PreOpenLid ?h - obj ?ph - pose ?q - conf ?pi - policy) (Lidded ?h - obj) (LidOpen ?h - obj ?pi - policy)
    (PreClose ?h - obj ?ph - pose ?q - conf ?pi - policy) (Closed ?h - obj ?pi - policy)
    (PreOpenDrawer ?h - obj ?ph - pose ?q - conf ?pi - policy) (Drawer ?h - obj) (DrawerOpen ?h - obj ?pi - policy)
    (InDrawer ?o - obj ?h - obj) (Slide ?o - obj ?h - obj ?p1 - pose ?p2 - pose))

  (:action move
    :parameters (?q1 - conf ?t - traj ?q2 - conf)
    :precondition (and (FreeMotion ?q1 ?t ?q2) (AtConf ?q1) (HandEmpty) (CanMove))
    :effect (and (AtConf ?q2) (not (AtConf ?q1)) (not (CanMove))))
  (:action move_holding
    :parameters (?q1 - conf ?t - traj ?q2 - conf ?o - obj ?g - grasp)
    :precondition (and (HoldingMotion ?q1 ?t ?q2 ?o ?g) (AtConf ?q1) (AtGrasp ?o ?g) (CanMove))
    :effect (and (AtConf ?q2) (not (AtConf ?q1)) (not (CanMove))))
  (:action pick
    :parameters (?o - obj ?p - pose ?g - grasp ?q - conf ?t - traj)
    ; nothing comes out of a closed drawer
    :precondition (and (Kin ?q ?t ?o ?g ?p) (AtPose ?o ?p) (HandEmpty) (AtConf ?q)
                       (forall (?h - obj) (imply (InDrawer ?o ?h) (DrawerOpen ?h drawer-policy))))
    :effect (and (AtGrasp ?o ?g) (CanMove) (not (AtPose ?o ?p)) (not (HandEmpty))))
  (:action place
    :parameters (?o - obj ?p - pose ?g - grasp ?q - conf ?t - traj)
    :precondition (and (Kin ?q ?t ?o ?g ?p) (Placement ?o ?p) (AtGrasp ?o ?g) (AtConf ?q))
    :effect (and (AtPose ?o ?p) (HandEmpty) (CanMove) (not (AtGrasp ?o ?g))))
  ; learned: from PreStack states to Stacked states; the object ends at its nominal pose
  (:action place-on
    :parameters (?o - obj ?g - grasp ?q1 - conf ?h - obj ?ph - pose ?p - pose ?pi - policy)
    :precondition (and (PreStack ?o ?g ?q1 ?h ?ph ?pi) (Stacking ?o ?h ?ph ?p) (Stacks ?o ?h)
                       (AtPose ?h ?ph) (AtGrasp ?o ?g) (AtConf ?q1))
    :effect (and (Stacked ?o ?h ?pi) (AtPose ?o ?p) (HandEmpty) (AtConf qhat) (CanMove)
                 (not (AtGrasp ?o ?g)) (not (AtConf ?q1))))
  ; learned, hand empty: from PreOpenLid states to LidOpen states. Only from a sampled start:
  ; straight after placing the mug (the paper's one section) the expert opened 7 lids of 11.
  (:action open-lid
    :parameters (?h - obj ?ph - pose ?q1 - conf ?pi - policy)
    :precondition (and (PreOpenLid ?h ?ph ?q1 ?pi) (Lidded ?h) (AtPose ?h ?ph) (HandEmpty)
                       (AtConf ?q1))
    :effect (and (LidOpen ?h ?pi) (AtConf qhat) (CanMove) (not (AtConf ?q1)) (not (Closed ?h close-policy))))
  ; learned, hand empty: from PreClose states to Closed states (an open lid)
  (:action close
    :parameters (?h - obj ?ph - pose ?q1 - conf ?pi - policy)
    ; from a sampled start, or straight after inserting (one section)
    :precondition (and (or (PreClose ?h ?ph ?q1 ?pi)
                           (and (= ?q1 qhat) (exists (?o - obj) (Inserted ?o ?h insert-policy))))
                       (Lidded ?h) (AtPose ?h ?ph) (HandEmpty) (AtConf ?q1) (LidOpen ?h open-policy))
    :effect (and (Closed ?h ?pi) (AtConf qhat) (CanMove) (not (AtConf ?q1)) (not (LidOpen ?h open-policy))))
  ; learned, hand empty: open the drawer; what is in it slides out with it
  (:action open-drawer
    :parameters (?h - obj ?ph - pose ?q1 - conf ?pi - policy ?o - obj ?p1 - pose ?p2 - pose)
    :precondition (and (PreOpenDrawer ?h ?ph ?q1 ?pi) (Drawer ?h) (AtPose ?h ?ph) (HandEmpty) (AtConf ?q1)
                       (InDrawer ?o ?h) (AtPose ?o ?p1) (Slide ?o ?h ?p1 ?p2) (not (DrawerOpen ?h ?pi)))
    :effect (and (DrawerOpen ?h ?pi) (AtConf qhat) (CanMove) (not (AtConf ?q1))
                 (AtPose ?o ?p2) (not (AtPose ?o ?p1))))
  ; learned: from PreInsert states to Inserted states; the object ends at its nominal pose
  (:action insert
    :parameters (?o - obj ?g - grasp ?q1 - conf ?h - obj ?ph - pose ?p - pose ?pi - policy)
    :precondition (and (PreInsert ?o ?g ?q1 ?h ?ph ?pi) (Insertion ?o ?h ?ph ?p) (Inserts ?o ?h)
                       (AtPose ?h ?ph) (AtGrasp ?o ?g) (AtConf ?q1) (LidOpen ?h open-policy))
    :effect (and (Inserted ?o ?h ?pi) (AtPose ?o ?p) (HandEmpty) (AtConf qhat) (CanMove)
                 (not (AtGrasp ?o ?g)) (not (AtConf ?q1)))))
