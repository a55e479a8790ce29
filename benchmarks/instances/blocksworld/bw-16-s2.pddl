(define (problem bw-16-2) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 b15 b16)
  (:init (handempty) (ontable b13) (on b1 b13) (on b3 b1) (clear b3) (ontable b12) (on b14 b12) (on b7 b14) (on b11 b7) (on b6 b11) (clear b6) (ontable b8) (on b4 b8) (clear b4) (ontable b9) (clear b9) (ontable b10) (on b5 b10) (on b15 b5) (on b16 b15) (clear b16) (ontable b2) (clear b2))
  (:goal (and (on b3 b5) (on b2 b3) (on b10 b2) (on b12 b4) (on b11 b12) (on b6 b16))))
