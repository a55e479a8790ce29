(define (problem swap) (:domain blocksworld)
  (:objects a b)
  (:init (on-table a) (on b a) (clear b) (arm-empty))
  (:goal (and (on a b))))
