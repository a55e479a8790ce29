; PDDLStream's derived-predicate blocksworld (its run_derived.py), written for this project: no
; clear predicate; a block is unsafe to take or stack on while something is on it.
(define (domain blocksworld)
  (:requirements :strips :negative-preconditions :existential-preconditions :derived-predicates)
  (:predicates (on-table ?x) (arm-empty) (holding ?x) (on ?x ?y) (unsafe ?y))
  (:action pickup
    :parameters (?x)
    :precondition (and (on-table ?x) (arm-empty) (not (unsafe ?x)))
    :effect (and (holding ?x) (not (on-table ?x)) (not (arm-empty))))
  (:action putdown
    :parameters (?x)
    :precondition (holding ?x)
    :effect (and (arm-empty) (on-table ?x) (not (holding ?x))))
  (:action stack
    :parameters (?x ?y)
    :precondition (and (holding ?x) (not (unsafe ?y)))
    :effect (and (arm-empty) (on ?x ?y) (not (holding ?x))))
  (:action unstack
    :parameters (?x ?y)
    :precondition (and (on ?x ?y) (arm-empty) (not (unsafe ?x)))
    :effect (and (holding ?x) (not (on ?x ?y)) (not (arm-empty))))
  (:derived (unsafe ?y) (exists (?x) (on ?x ?y))))
