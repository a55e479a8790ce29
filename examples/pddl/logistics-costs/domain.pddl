; Logistics with action costs: loading is cheap, driving costs by city, flights by distance.
(define (domain logistics-costs)
  (:requirements :strips :typing :action-costs :equality :negative-preconditions)
  (:types truck airplane - vehicle
          package vehicle - physobj
          airport - location
          city location physobj - object)
  (:predicates (in-city ?loc - location ?city - city)
               (at ?obj - physobj ?loc - location)
               (in ?pkg - package ?veh - vehicle))
  (:functions (total-cost) - number
              (drive-cost ?city - city) - number
              (flight-cost ?from ?to - airport) - number)
  (:action load
    :parameters (?pkg - package ?veh - vehicle ?loc - location)
    :precondition (and (at ?veh ?loc) (at ?pkg ?loc))
    :effect (and (not (at ?pkg ?loc)) (in ?pkg ?veh) (increase (total-cost) 1)))
  (:action unload
    :parameters (?pkg - package ?veh - vehicle ?loc - location)
    :precondition (and (at ?veh ?loc) (in ?pkg ?veh))
    :effect (and (not (in ?pkg ?veh)) (at ?pkg ?loc) (increase (total-cost) 1)))
  (:action drive-truck
    :parameters (?truck - truck ?from ?to - location ?city - city)
    :precondition (and (at ?truck ?from) (in-city ?from ?city) (in-city ?to ?city)
                       (not (= ?from ?to)))
    :effect (and (not (at ?truck ?from)) (at ?truck ?to)
                 (increase (total-cost) (drive-cost ?city))))
  (:action fly-airplane
    :parameters (?airplane - airplane ?from ?to - airport)
    :precondition (and (at ?airplane ?from) (not (= ?from ?to)))
    :effect (and (not (at ?airplane ?from)) (at ?airplane ?to)
                 (increase (total-cost) (flight-cost ?from ?to)))))
