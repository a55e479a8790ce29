; A robot on a grid with walls delivers parcels between named places. Paths between places come
; from a stream (a breadth-first search on the map), costs from their length; a place walled off
; has no path to it, and the planner finds that out by the stream failing.
(define (domain grid-delivery)
  (:requirements :strips :typing :action-costs)
  (:types place parcel path)
  (:predicates (Place ?c - place) (Route ?p - path) (Path ?from - place ?p - path ?to - place)
               (At ?c - place) (ParcelAt ?p - parcel ?c - place) (Carrying ?p - parcel) (Free))
  (:functions (Length ?p - path))
  (:action drive
    :parameters (?from - place ?p - path ?to - place)
    :precondition (and (Path ?from ?p ?to) (At ?from))
    :effect (and (At ?to) (not (At ?from)) (increase (total-cost) (Length ?p))))
  (:action pick
    :parameters (?x - parcel ?c - place)
    :precondition (and (At ?c) (ParcelAt ?x ?c) (Free))
    :effect (and (Carrying ?x) (not (ParcelAt ?x ?c)) (not (Free)) (increase (total-cost) 1)))
  (:action drop
    :parameters (?x - parcel ?c - place)
    :precondition (and (At ?c) (Carrying ?x))
    :effect (and (ParcelAt ?x ?c) (Free) (not (Carrying ?x)) (increase (total-cost) 1))))
