; Square (robosuite NutAssembly, square nut): pick the nut and put it on the peg. Moving and
; picking are planned; inserting the nut onto the peg is a learned action, whose end
; configuration is unknown until it runs (the constant qhat), so the executor replans after it.
; Fixtures are objects too: they have a pose, and never move.
(define (domain square)
  (:requirements :strips :typing :negative-preconditions)
  (:types obj pose grasp conf traj policy)
  (:constants qhat - conf insert-policy - policy)
  (:predicates
    ; certified by streams
    (Pose ?o - obj ?p - pose) (Grasp ?o - obj ?g - grasp) (Conf ?q - conf) (Traj ?t - traj)
    (Kin ?q - conf ?t - traj ?o - obj ?g - grasp ?p - pose)
    (FreeMotion ?q1 - conf ?t - traj ?q2 - conf)
    (HoldingMotion ?q1 - conf ?t - traj ?q2 - conf ?o - obj ?g - grasp)
    (PreInsert ?o - obj ?g - grasp ?q - conf ?h - obj ?ph - pose ?pi - policy)
    (Insertion ?o - obj ?h - obj ?ph - pose ?p - pose)
    ; static
    (Movable ?o - obj) (Placement ?o - obj ?p - pose) (Peg ?h - obj)
    ; fluent
    (AtConf ?q - conf) (HandEmpty) (CanMove) (AtPose ?o - obj ?p - pose) (AtGrasp ?o - obj ?g - grasp)
    (Inserted ?o - obj ?h - obj ?pi - policy))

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
    :precondition (and (Kin ?q ?t ?o ?g ?p) (AtPose ?o ?p) (HandEmpty) (AtConf ?q))
    :effect (and (AtGrasp ?o ?g) (CanMove) (not (AtPose ?o ?p)) (not (HandEmpty))))
  (:action place
    :parameters (?o - obj ?p - pose ?g - grasp ?q - conf ?t - traj)
    :precondition (and (Kin ?q ?t ?o ?g ?p) (Placement ?o ?p) (AtGrasp ?o ?g) (AtConf ?q))
    :effect (and (AtPose ?o ?p) (HandEmpty) (CanMove) (not (AtGrasp ?o ?g))))
  ; learned: from PreInsert states to Inserted states; the nut ends at its nominal insertion pose
  (:action insert
    :parameters (?o - obj ?g - grasp ?q1 - conf ?h - obj ?ph - pose ?p - pose ?pi - policy)
    :precondition (and (PreInsert ?o ?g ?q1 ?h ?ph ?pi) (Insertion ?o ?h ?ph ?p) (Peg ?h)
                       (AtPose ?h ?ph) (AtGrasp ?o ?g) (AtConf ?q1))
    :effect (and (Inserted ?o ?h ?pi) (AtPose ?o ?p) (HandEmpty) (AtConf qhat) (CanMove)
                 (not (AtGrasp ?o ?g)) (not (AtConf ?q1)))))
