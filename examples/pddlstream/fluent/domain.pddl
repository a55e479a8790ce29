; PDDLStream's advanced/fluent example, written for this project: whether a block can be picked
; depends on what is on the table (a fluent stream); clean and cook b1, which cooking dirties.
(define (domain fluent)
  (:requirements :strips)
  (:predicates
    (Block ?b) (OnTable ?b) (Holding ?b) (Pickable ?b ?t) (Cleanable ?b) (Clean ?b) (Cooked ?b))
  (:action pick
    :parameters (?b ?t)
    :precondition (and (Pickable ?b ?t) (OnTable ?b))
    :effect (and (Holding ?b) (not (OnTable ?b))))
  (:action clean
    :parameters (?b)
    :precondition (and (Cleanable ?b) (Holding ?b))
    :effect (Clean ?b))
  (:action cook
    :parameters (?b)
    :precondition (and (Block ?b) (Clean ?b) (Holding ?b))
    :effect (and (Cooked ?b) (not (Clean ?b)))))
