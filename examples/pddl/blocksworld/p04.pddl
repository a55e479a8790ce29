(define (problem bw-4-3) (:domain blocksworld)
  (:objects b1 b2 b3 b4)
  (:init (handempty) (ontable b4) (on b1 b4) (on b2 b1) (clear b2) (ontable b3) (clear b3))
  (:goal (and (on b1 b3) (on b2 b1) (on b4 b2))))
