(define (problem large-5) (:domain counting)
  (:objects zero)
  (:init (Integer zero))
  (:goal (Goal)))
