; A discrete kitchen in the style of PDDLStream's example domains: untyped, static facts that a
; stream would certify (Kin, Motion, CFree), derived predicates, a forall/imply precondition, and
; action costs given by a function. No :requirements beyond :strips are declared, as is common
; in such domains; the reader warns and goes on.
(define (domain kitchen)
  (:requirements :strips)
  (:predicates
    (Block ?b) (Pose ?b ?p) (Conf ?q) (Region ?r) (Stove ?r) (Sink ?r)
    (Kin ?b ?q ?p) (Motion ?q1 ?q2) (CFree ?b1 ?p1 ?b2 ?p2) (Contained ?b ?p ?r)
    (AtPose ?b ?p) (AtConf ?q) (Holding ?b) (HandEmpty) (CanMove) (Cleaned ?b) (Cooked ?b)
    (In ?b ?r) (UnsafePose ?b ?p))
  (:functions (Distance ?q1 ?q2))
  (:action move
    :parameters (?q1 ?q2)
    :precondition (and (Motion ?q1 ?q2) (AtConf ?q1) (CanMove))
    :effect (and (AtConf ?q2) (not (AtConf ?q1)) (not (CanMove))
                 (increase (total-cost) (Distance ?q1 ?q2))))
  (:action pick
    :parameters (?b ?p ?q)
    :precondition (and (Kin ?b ?q ?p) (AtConf ?q) (AtPose ?b ?p) (HandEmpty))
    :effect (and (Holding ?b) (CanMove) (not (AtPose ?b ?p)) (not (HandEmpty))
                 (increase (total-cost) 1)))
  (:action place
    :parameters (?b ?p ?q)
    :precondition (and (Kin ?b ?q ?p) (AtConf ?q) (Holding ?b) (not (UnsafePose ?b ?p))
                       (forall (?b2 ?p2) (imply (AtPose ?b2 ?p2) (CFree ?b ?p ?b2 ?p2))))
    :effect (and (AtPose ?b ?p) (HandEmpty) (CanMove) (not (Holding ?b))
                 (increase (total-cost) 1)))
  (:action clean
    :parameters (?b ?r)
    :precondition (and (Block ?b) (Sink ?r) (In ?b ?r))
    :effect (Cleaned ?b))
  (:action cook
    :parameters (?b ?r)
    :precondition (and (Block ?b) (Stove ?r) (In ?b ?r) (Cleaned ?b))
    :effect (and (Cooked ?b) (not (Cleaned ?b))))
  (:derived (In ?b ?r)
    (exists (?p) (and (Contained ?b ?p ?r) (AtPose ?b ?p))))
  (:derived (UnsafePose ?b ?p)
    (exists (?b2 ?p2) (and (Pose ?b ?p) (Pose ?b2 ?p2) (AtPose ?b2 ?p2)
                           (not (= ?b ?b2)) (not (CFree ?b ?p ?b2 ?p2))))))
