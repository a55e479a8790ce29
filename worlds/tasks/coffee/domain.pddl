; Coffee (mimicgen Coffee): put the pod into the machine's holder and close the lid. Inserting
; and closing are learned; they follow each other and form one handoff section (closing may
; start from wherever inserting ended, qhat, right after inserting).
(define (domain coffee)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :equality)
  (:types obj pose grasp conf traj policy)
  (:constants qhat - conf insert-policy close-policy - policy)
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
    (PreClose ?h - obj ?ph - pose ?q - conf ?pi - policy) (Lidded ?h - obj) (Closed ?h - obj ?pi - policy))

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
    ; not through a closed lid
    :precondition (and (PreInsert ?o ?g ?q1 ?h ?ph ?pi) (Insertion ?o ?h ?ph ?p) (Inserts ?o ?h)
                       (AtPose ?h ?ph) (AtGrasp ?o ?g) (AtConf ?q1) (not (Closed ?h close-policy)))
    :effect (and (Inserted ?o ?h ?pi) (AtPose ?o ?p) (HandEmpty) (AtConf qhat) (CanMove)
                 (not (AtGrasp ?o ?g)) (not (AtConf ?q1))))
  ; learned, hand empty: from PreClose states to Closed states
  (:action close
    :parameters (?h - obj ?ph - pose ?q1 - conf ?pi - policy)
    ; from a sampled start, or straight after inserting (one section)
    :precondition (and (or (PreClose ?h ?ph ?q1 ?pi)
                           (and (= ?q1 qhat) (exists (?o - obj) (Inserted ?o ?h insert-policy))))
                       (Lidded ?h) (AtPose ?h ?ph) (HandEmpty) (AtConf ?q1))
    :effect (and (Closed ?h ?pi) (AtConf qhat) (CanMove) (not (AtConf ?q1)))))
