(define (problem bw-12-2) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12)
  (:init (handempty) (ontable b10) (on b4 b10) (on b11 b4) (clear b11) (ontable b12) (clear b12) (ontable b5) (on b3 b5) (on b1 b3) (clear b1) (ontable b8) (on b6 b8) (clear b6) (ontable b7) (clear b7) (ontable b9) (clear b9) (ontable b2) (clear b2))
  (:goal (and (on b5 b8) (on b1 b4) (on b7 b3) (on b12 b9))))
