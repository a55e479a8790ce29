; Briefcase world (Pednault's ADL example), extended: moving the briefcase moves everything in
; it (forall + when), a move needs fuel or a downhill road (or), the briefcase can only be
; locked when everything inside it is valuable (forall + imply), and unlocking needs some key
; at the briefcase's location (exists).
(define (domain briefcase)
  (:requirements :typing :conditional-effects :universal-preconditions
                 :existential-preconditions :disjunctive-preconditions
                 :negative-preconditions :equality)
  (:types location portable - object key - portable)
  (:predicates (at ?p - portable ?l - location) (in ?p - portable) (is-at ?l - location)
               (downhill ?from ?to - location) (fuel) (valuable ?p - portable)
               (locked) (key-for-case ?k - key))
  (:action move
    :parameters (?from ?to - location)
    :precondition (and (is-at ?from) (not (= ?from ?to)) (or (fuel) (downhill ?from ?to)))
    :effect (and (is-at ?to) (not (is-at ?from))
                 (forall (?p - portable)
                   (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))))
  (:action put-in
    :parameters (?p - portable ?l - location)
    :precondition (and (not (in ?p)) (at ?p ?l) (is-at ?l) (not (locked)))
    :effect (in ?p))
  (:action take-out
    :parameters (?p - portable)
    :precondition (and (in ?p) (not (locked)))
    :effect (not (in ?p)))
  (:action lock
    :parameters ()
    :precondition (and (not (locked)) (forall (?p - portable) (imply (in ?p) (valuable ?p))))
    :effect (locked))
  (:action unlock
    :parameters ()
    :precondition (and (locked)
                       (exists (?k - key ?l - location)
                         (and (key-for-case ?k) (at ?k ?l) (is-at ?l) (not (in ?k)))))
    :effect (not (locked))))
