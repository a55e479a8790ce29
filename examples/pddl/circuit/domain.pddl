; Switches and lamps with derived predicates: power flows from sources through closed switches
; (a recursive derived predicate); a node is safe to repair only when it is unpowered (a negated
; derived predicate, computed in a later stratum); the goal asks for a derived fact.
(define (domain circuit)
  (:requirements :typing :derived-predicates :negative-preconditions :existential-preconditions)
  (:types node switch)
  (:predicates (source ?n - node) (wire ?from ?to - node ?s - switch) (closed ?s - switch)
               (broken ?n - node) (lamp ?n - node)
               (powered ?n - node) (safe ?n - node) (lit ?n - node))
  (:derived (powered ?n - node) (source ?n))
  (:derived (powered ?n - node)
    (exists (?m - node ?s - switch) (and (wire ?m ?n ?s) (closed ?s) (powered ?m))))
  (:derived (safe ?n - node) (not (powered ?n)))
  (:derived (lit ?n - node) (and (lamp ?n) (powered ?n) (not (broken ?n))))
  (:action close-switch
    :parameters (?s - switch)
    :precondition (not (closed ?s))
    :effect (closed ?s))
  (:action open-switch
    :parameters (?s - switch)
    :precondition (closed ?s)
    :effect (not (closed ?s)))
  (:action repair
    :parameters (?n - node)
    :precondition (and (broken ?n) (safe ?n))
    :effect (not (broken ?n))))
