; PDDLStream's advanced/adl example, written for this project: an implication as a precondition
; and a disjunctive goal, one of whose parts cannot be reached.
(define (domain debug)
  (:requirements :strips :adl)
  (:predicates (A) (B) (P1 ?o) (P2 ?o) (Goal) (Unachievable))
  (:action imply-act
    :parameters ()
    :precondition (imply (A) (B))
    :effect (Goal)))
