(define (problem logistics-2-4-2) (:domain logistics)
  (:objects c1 c2 - city c1-l1 c2-l1 - airport
            c1-l2 c1-l3 c2-l2 c2-l3 - location t1 t2 - truck
            a1 a2 - airplane p1 p2 p3 p4 - package)
  (:init (in-city c1-l1 c1) (in-city c1-l2 c1) (in-city c1-l3 c1) (in-city c2-l1 c2) (in-city c2-l2 c2) (in-city c2-l3 c2) (at t1 c1-l1) (at t2 c2-l1) (at a1 c1-l1) (at a2 c2-l1) (at p1 c1-l2) (at p2 c1-l3) (at p3 c1-l2) (at p4 c1-l1))
  (:goal (and (at p1 c2-l1) (at p2 c2-l3) (at p3 c2-l3) (at p4 c2-l3))))
