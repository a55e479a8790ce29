; Blocks on a line, untyped and in PDDLStream's style: a pose is a position on the line, regions
; are intervals, and a block can only be placed where it overlaps no other block.
(define (domain line-world)
  (:requirements :strips :equality :negative-preconditions :derived-predicates
                 :existential-preconditions)
  (:predicates
    (Block ?b) (Region ?r) (Pose ?b ?p) (Contained ?b ?p ?r) (CFree ?b1 ?p1 ?b2 ?p2)
    (AtPose ?b ?p) (Holding ?b) (HandEmpty)
    (In ?b ?r) (Unsafe ?b ?p))
  (:action pick
    :parameters (?b ?p)
    :precondition (and (Block ?b) (AtPose ?b ?p) (HandEmpty))
    :effect (and (Holding ?b) (not (AtPose ?b ?p)) (not (HandEmpty))))
  (:action place
    :parameters (?b ?p)
    :precondition (and (Pose ?b ?p) (Holding ?b) (not (Unsafe ?b ?p)))
    :effect (and (AtPose ?b ?p) (HandEmpty) (not (Holding ?b))))
  (:derived (In ?b ?r)
    (exists (?p) (and (Contained ?b ?p ?r) (AtPose ?b ?p))))
  (:derived (Unsafe ?b ?p)
    (exists (?b2 ?p2) (and (Pose ?b ?p) (AtPose ?b2 ?p2) (not (= ?b ?b2)) (not (CFree ?b ?p ?b2 ?p2))))))
