; PDDLStream's continuous_tamp problems, written for this project: blocks two units wide lie on a
; line, regions are intervals of it, and robots hover above, picking a block from straight above
; and carrying it at a safe height. Poses, grasps, configurations and trajectories are stream
; outputs (stream.pddl, streams.py); a block is placed only clear of every block still down.
(define (domain continuous-tamp)
  (:requirements :strips :typing :equality :universal-preconditions :disjunctive-preconditions
                 :existential-preconditions :derived-predicates :action-costs)
  (:types robot block region pose grasp conf traj)
  (:predicates
    ; certified by streams
    (Pose ?b - block ?p - pose) (Grasp ?b - block ?g - grasp) (Conf ?q - conf) (Traj ?t - traj)
    (Contain ?b - block ?p - pose ?s - region) (Kin ?b - block ?q - conf ?p - pose ?g - grasp)
    (Motion ?q1 - conf ?t - traj ?q2 - conf) (CFree ?b1 - block ?p1 - pose ?b2 - block ?p2 - pose)
    ; static
    (Robot ?r - robot) (Block ?b - block) (Region ?s - region) (Placeable ?b - block ?s - region)
    (Stove ?s - region)
    ; fluent
    (AtPose ?b - block ?p - pose) (AtGrasp ?r - robot ?b - block ?g - grasp)
    (AtConf ?r - robot ?q - conf) (HandEmpty ?r - robot) (CanMove ?r - robot) (Cooked ?b - block)
    ; derived
    (In ?b - block ?s - region) (Holding ?r - robot ?b - block))
  (:functions (Dist ?q1 ?q2 - conf) (ManipulateCost))

  ; A robot moves once between manipulations.
  (:action move
    :parameters (?r - robot ?q1 - conf ?t - traj ?q2 - conf)
    :precondition (and (Robot ?r) (Motion ?q1 ?t ?q2) (AtConf ?r ?q1) (CanMove ?r))
    :effect (and (AtConf ?r ?q2) (not (AtConf ?r ?q1)) (not (CanMove ?r))
                 (increase (total-cost) (Dist ?q1 ?q2))))
  (:action pick
    :parameters (?r - robot ?b - block ?p - pose ?g - grasp ?q - conf)
    :precondition (and (Robot ?r) (Kin ?b ?q ?p ?g) (AtConf ?r ?q) (AtPose ?b ?p) (HandEmpty ?r))
    :effect (and (AtGrasp ?r ?b ?g) (CanMove ?r) (not (AtPose ?b ?p)) (not (HandEmpty ?r))
                 (increase (total-cost) (ManipulateCost))))
  (:action place
    :parameters (?r - robot ?b - block ?p - pose ?g - grasp ?q - conf)
    :precondition (and (Robot ?r) (Kin ?b ?q ?p ?g) (AtConf ?r ?q) (AtGrasp ?r ?b ?g)
                       (forall (?b2 - block ?p2 - pose)
                         (imply (and (Pose ?b2 ?p2) (AtPose ?b2 ?p2)) (CFree ?b ?p ?b2 ?p2))))
    :effect (and (AtPose ?b ?p) (HandEmpty ?r) (CanMove ?r) (not (AtGrasp ?r ?b ?g))
                 (increase (total-cost) (ManipulateCost))))
  (:action cook
    :parameters (?b - block ?s - region)
    :precondition (and (Placeable ?b ?s) (Stove ?s) (In ?b ?s))
    :effect (and (Cooked ?b) (increase (total-cost) (ManipulateCost))))

  (:derived (In ?b - block ?s - region)
    (exists (?p - pose) (and (Contain ?b ?p ?s) (AtPose ?b ?p))))
  (:derived (Holding ?r - robot ?b - block)
    (exists (?g - grasp) (and (Robot ?r) (Grasp ?b ?g) (AtGrasp ?r ?b ?g)))))
