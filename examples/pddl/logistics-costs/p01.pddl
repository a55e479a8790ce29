(define (problem logistics-costs-2-2)
  (:domain logistics-costs)
  (:objects c1 c2 - city
            a1 a2 - airport
            l1 l2 - location
            t1 t2 - truck
            plane - airplane
            p1 p2 - package)
  (:init (in-city a1 c1) (in-city l1 c1) (in-city a2 c2) (in-city l2 c2)
         (at t1 l1) (at t2 a2) (at plane a1)
         (at p1 l1) (at p2 a2)
         (= (drive-cost c1) 2) (= (drive-cost c2) 5)
         (= (flight-cost a1 a2) 10) (= (flight-cost a2 a1) 10)
         (= (total-cost) 0))
  (:goal (and (at p1 l2) (at p2 a1)))
  (:metric minimize (total-cost)))
