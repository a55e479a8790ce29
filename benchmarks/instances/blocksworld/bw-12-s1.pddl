(define (problem bw-12-1) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12)
  (:init (handempty) (ontable b8) (on b12 b8) (on b1 b12) (on b6 b1) (on b7 b6) (on b11 b7) (clear b11) (ontable b9) (clear b9) (ontable b4) (clear b4) (ontable b5) (on b2 b5) (clear b2) (ontable b10) (clear b10) (ontable b3) (clear b3))
  (:goal (and (on b2 b6) (on b5 b11) (on b10 b5) (on b12 b10) (on b9 b3) (on b1 b4))))
