; A 2-D pick-and-place kitchen seen from above: square blocks on a table, a robot hand that moves
; above them, a stove region where blocks are cooked. Poses, configurations and trajectories come
; from streams (stream.pddl, streams.py); placing a block needs it clear of every other block.
(define (domain kitchen-2d)
  (:requirements :strips :typing :equality :negative-preconditions :universal-preconditions
                 :disjunctive-preconditions :existential-preconditions :derived-predicates
                 :action-costs)
  (:types block region pose conf traj)
  (:predicates
    ; certified by streams
    (Pose ?b - block ?p - pose) (Conf ?q - conf) (Kin ?b - block ?p - pose ?q - conf)
    (Motion ?q1 - conf ?t - traj ?q2 - conf) (Contained ?b - block ?p - pose ?r - region)
    (CFree ?b1 - block ?p1 - pose ?b2 - block ?p2 - pose)
    ; static
    (Placeable ?b - block ?r - region) (Stove ?r - region)
    ; fluent
    (AtPose ?b - block ?p - pose) (AtConf ?q - conf) (Holding ?b - block) (HandEmpty) (CanMove)
    (Cooked ?b - block)
    ; derived
    (In ?b - block ?r - region))
  (:functions (Distance ?q1 ?q2 - conf))

  (:action move
    :parameters (?q1 - conf ?t - traj ?q2 - conf)
    :precondition (and (Motion ?q1 ?t ?q2) (AtConf ?q1) (CanMove))
    :effect (and (AtConf ?q2) (not (AtConf ?q1)) (not (CanMove))
                 (increase (total-cost) (Distance ?q1 ?q2))))
  (:action pick
    :parameters (?b - block ?p - pose ?q - conf)
    :precondition (and (Kin ?b ?p ?q) (AtConf ?q) (AtPose ?b ?p) (HandEmpty))
    :effect (and (Holding ?b) (CanMove) (not (AtPose ?b ?p)) (not (HandEmpty))
                 (increase (total-cost) 1)))
  (:action place
    :parameters (?b - block ?p - pose ?q - conf)
    :precondition (and (Kin ?b ?p ?q) (AtConf ?q) (Holding ?b)
                       (forall (?b2 - block ?p2 - pose)
                         (imply (AtPose ?b2 ?p2) (CFree ?b ?p ?b2 ?p2))))
    :effect (and (AtPose ?b ?p) (HandEmpty) (CanMove) (not (Holding ?b))
                 (increase (total-cost) 1)))
  (:action cook
    :parameters (?b - block ?r - region)
    :precondition (and (Stove ?r) (In ?b ?r))
    :effect (and (Cooked ?b) (increase (total-cost) 1)))

  (:derived (In ?b - block ?r - region)
    (exists (?p - pose) (and (Contained ?b ?p ?r) (AtPose ?b ?p)))))
