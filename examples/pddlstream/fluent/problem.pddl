(define (problem clean-and-cook) (:domain fluent)
  (:objects b1 b2)
  (:init (Block b1) (Block b2) (OnTable b1) (OnTable b2))
  (:goal (and (Clean b1) (Cooked b1))))
