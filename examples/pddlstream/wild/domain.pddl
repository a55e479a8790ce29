; PDDLStream's advanced/wild example, written for this project: cut a carrot (an interval) at
; sampled fractions and move the pieces so that one lies at every location; a cut costs more the
; smaller its shorter piece. Split is a predicate only the streams use.
(define (domain wild)
  (:requirements :strips :existential-preconditions :action-costs)
  (:predicates (Carrot ?c) (Cut ?c0 ?s ?c1 ?c2) (Loc ?l) (AtLoc ?c ?l))
  (:functions (SplitCost ?c0 ?s))
  (:action move
    :parameters (?c ?l1 ?l2)
    :precondition (and (Carrot ?c) (Loc ?l1) (Loc ?l2) (AtLoc ?c ?l1))
    :effect (and (AtLoc ?c ?l2) (not (AtLoc ?c ?l1)) (increase (total-cost) 1)))
  (:action cut
    :parameters (?l ?c0 ?s ?c1 ?c2)
    :precondition (and (Loc ?l) (Cut ?c0 ?s ?c1 ?c2) (AtLoc ?c0 ?l))
    :effect (and (AtLoc ?c1 ?l) (AtLoc ?c2 ?l) (not (AtLoc ?c0 ?l))
                 (increase (total-cost) (SplitCost ?c0 ?s)))))
