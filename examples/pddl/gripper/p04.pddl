(define (problem gripper-4) (:domain gripper)
  (:objects rooma roomb left right ball1 ball2 ball3 ball4)
  (:init (room rooma) (room roomb) (gripper left) (gripper right) (at-robby rooma) (free left) (free right) (ball ball1) (ball ball2) (ball ball3) (ball ball4) (at ball1 rooma) (at ball2 rooma) (at ball3 rooma) (at ball4 rooma))
  (:goal (and (at ball1 roomb) (at ball2 roomb) (at ball3 roomb) (at ball4 roomb))))
