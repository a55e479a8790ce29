; PDDLStream's advanced/counting example, written for this project: reach a large integer from 0
; by increments and decrements; only increments get there.
(define (domain counting)
  (:requirements :strips)
  (:predicates (Integer ?x) (Large ?x) (Small ?x) (Goal))
  (:action achieve
    :parameters (?x)
    :precondition (Large ?x)
    :effect (Goal)))
