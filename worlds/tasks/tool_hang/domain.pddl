; Tool Hang (robosuite ToolHang): insert the frame into the stand, then hang the tool on the
; frame's hook. Both are learned actions (two handoff sections): move, pick(frame), move,
; insert(frame), move, pick(tool), move, hang(tool).
(define (domain tool_hang)
  (:requirements :strips :typing :negative-preconditions :existential-preconditions)
  (:types obj pose grasp conf traj policy)
  (:constants qhat - conf insert-policy hang-policy - policy)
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
    (PreInsert ?o - obj ?g - grasp ?q - conf ?h - obj ?ph - pose ?pi - policy)
    (Insertion ?o - obj ?h - obj ?ph - pose ?p - pose) (Inserts ?o - obj ?h - obj)
    (Inserted ?o - obj ?h - obj ?pi - policy)
    (PreHang ?o - obj ?g - grasp ?q - conf ?h - obj ?ph - pose ?pi - policy)
    (Hanging ?o - obj ?h - obj ?ph - pose ?p - pose) (Hangs ?o - obj ?h - obj)
    (Hung ?o - obj ?h - obj ?pi - policy))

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
  ; learned: from PreInsert states to Inserted states; the object ends at its nominal pose
  (:action insert
    :parameters (?o - obj ?g - grasp ?q1 - conf ?h - obj ?ph - pose ?p - pose ?pi - policy)
    :precondition (and (PreInsert ?o ?g ?q1 ?h ?ph ?pi) (Insertion ?o ?h ?ph ?p) (Inserts ?o ?h)
                       (AtPose ?h ?ph) (AtGrasp ?o ?g) (AtConf ?q1))
    :effect (and (Inserted ?o ?h ?pi) (AtPose ?o ?p) (HandEmpty) (AtConf qhat) (CanMove)
                 (not (AtGrasp ?o ?g)) (not (AtConf ?q1))))
  ; learned: from PreHang states to Hung states; the object ends at its nominal pose
  (:action hang
    :parameters (?o - obj ?g - grasp ?q1 - conf ?h - obj ?ph - pose ?p - pose ?pi - policy)
    ; only on a frame standing in the stand: on one lying on the table, the planner tried
    ; hanging first and spent 1.5 s on each pre-hang sample, all below the table
    :precondition (and (PreHang ?o ?g ?q1 ?h ?ph ?pi) (Hanging ?o ?h ?ph ?p) (Hangs ?o ?h)
                       (exists (?s - obj) (Inserted ?h ?s insert-policy))
                       (AtPose ?h ?ph) (AtGrasp ?o ?g) (AtConf ?q1))
    :effect (and (Hung ?o ?h ?pi) (AtPose ?o ?p) (HandEmpty) (AtConf qhat) (CanMove)
                 (not (AtGrasp ?o ?g)) (not (AtConf ?q1)))))
