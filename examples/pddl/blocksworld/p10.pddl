(define (problem bw-10-7) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10)
  (:init (handempty) (ontable b9) (on b2 b9) (on b5 b2) (on b1 b5) (on b3 b1) (clear b3) (ontable b4) (on b8 b4) (clear b8) (ontable b10) (clear b10) (ontable b7) (on b6 b7) (clear b6))
  (:goal (and (on b7 b6) (on b8 b7) (on b9 b8) (on b3 b9) (on b2 b3) (on b4 b2) (on b10 b5))))
