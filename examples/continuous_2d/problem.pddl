(define (problem kitchen-2d-3-0) (:domain kitchen-2d)
  (:objects
    b0 b1 b2 - block
    p-b0 p-b1 p-b2 - pose
    q0 - conf
    table stove - region)
  (:init
    (AtConf q0) (Conf q0) (HandEmpty) (CanMove) (Stove stove) (Placeable b0 table) (Placeable b0 stove) (Pose b0 p-b0) (AtPose b0 p-b0) (Placeable b1 table) (Placeable b1 stove) (Pose b1 p-b1) (AtPose b1 p-b1) (Placeable b2 table) (Placeable b2 stove) (Pose b2 p-b2) (AtPose b2 p-b2)
    (= (total-cost) 0))
  (:goal (and (Cooked b0)))
  (:metric minimize (total-cost)))
