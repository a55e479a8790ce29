(define (problem swap) (:domain blocksworld)
  (:objects a b)
  (:init (on-table a) (on b a) (arm-empty))
  (:goal (and (on a b))))
