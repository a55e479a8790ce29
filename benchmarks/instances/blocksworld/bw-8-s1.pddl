(define (problem bw-8-1) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8)
  (:init (handempty) (ontable b4) (on b7 b4) (on b6 b7) (clear b6) (ontable b2) (clear b2) (ontable b8) (on b1 b8) (clear b1) (ontable b5) (on b3 b5) (clear b3))
  (:goal (and (on b4 b3) (on b1 b4) (on b6 b2))))
