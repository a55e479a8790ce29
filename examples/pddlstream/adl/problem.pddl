(define (problem imply) (:domain debug)
  (:objects ten)
  (:init (B) (P1 ten))
  (:goal (or (Goal) (Unachievable))))
