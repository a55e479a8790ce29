(define (problem bw-12-3) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12)
  (:init (handempty) (ontable b2) (on b11 b2) (on b12 b11) (on b5 b12) (on b9 b5) (on b4 b9) (clear b4) (ontable b8) (on b1 b8) (on b7 b1) (clear b7) (ontable b6) (on b3 b6) (on b10 b3) (clear b10))
  (:goal (and (on b2 b3) (on b1 b2) (on b12 b11) (on b6 b12) (on b4 b6) (on b9 b4))))
