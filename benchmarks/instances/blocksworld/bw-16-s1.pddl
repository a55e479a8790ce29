(define (problem bw-16-1) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 b15 b16)
  (:init (handempty) (ontable b3) (on b11 b3) (on b1 b11) (on b7 b1) (on b6 b7) (on b9 b6) (clear b9) (ontable b15) (clear b15) (ontable b4) (on b5 b4) (clear b5) (ontable b8) (on b12 b8) (on b10 b12) (clear b10) (ontable b16) (clear b16) (ontable b2) (clear b2) (ontable b13) (on b14 b13) (clear b14))
  (:goal (and (on b7 b14) (on b13 b7) (on b8 b13) (on b10 b9) (on b6 b10) (on b12 b6) (on b5 b12) (on b3 b15) (on b16 b3) (on b1 b2) (on b11 b1))))
