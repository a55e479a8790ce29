(define (problem logistics-3-5-1) (:domain logistics)
  (:objects c1 c2 c3 - city c1-l1 c2-l1 c3-l1 - airport
            c1-l2 c1-l3 c2-l2 c2-l3 c3-l2 c3-l3 - location t1 t2 t3 - truck
            a1 a2 - airplane p1 p2 p3 p4 p5 - package)
  (:init (in-city c1-l1 c1) (in-city c1-l2 c1) (in-city c1-l3 c1) (in-city c2-l1 c2) (in-city c2-l2 c2) (in-city c2-l3 c2) (in-city c3-l1 c3) (in-city c3-l2 c3) (in-city c3-l3 c3) (at t1 c1-l1) (at t2 c2-l3) (at t3 c3-l1) (at a1 c2-l1) (at a2 c1-l1) (at p1 c3-l2) (at p2 c3-l2) (at p3 c2-l1) (at p4 c3-l2) (at p5 c3-l1))
  (:goal (and (at p1 c3-l3) (at p2 c3-l1) (at p3 c1-l2) (at p4 c1-l1) (at p5 c3-l2))))
