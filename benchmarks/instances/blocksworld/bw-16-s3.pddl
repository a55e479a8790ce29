(define (problem bw-16-3) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 b11 b12 b13 b14 b15 b16)
  (:init (handempty) (ontable b5) (on b12 b5) (on b11 b12) (on b14 b11) (on b4 b14) (on b2 b4) (clear b2) (ontable b13) (on b10 b13) (clear b10) (ontable b7) (on b1 b7) (clear b1) (ontable b16) (on b15 b16) (clear b15) (ontable b6) (on b9 b6) (clear b9) (ontable b3) (clear b3) (ontable b8) (clear b8))
  (:goal (and (on b2 b15) (on b3 b6) (on b4 b3) (on b10 b14) (on b5 b13) (on b1 b7))))
