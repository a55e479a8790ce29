(define (problem bw-8-2) (:domain blocksworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8)
  (:init (handempty) (ontable b6) (on b4 b6) (on b2 b4) (clear b2) (ontable b5) (clear b5) (ontable b3) (clear b3) (ontable b7) (clear b7) (ontable b8) (clear b8) (ontable b1) (clear b1))
  (:goal (and (on b8 b2) (on b3 b8) (on b7 b3) (on b4 b7) (on b5 b4) (on b6 b1))))
