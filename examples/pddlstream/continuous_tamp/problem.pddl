(define (problem tight-2) (:domain continuous-tamp)
  (:objects
    r0 - robot
    A B - block
    grey red - region
    p-A p-B  - pose
    q-r0 - conf)
  (:init
    (= (ManipulateCost) 1) (= (total-cost) 0) (Block A) (Pose A p-A) (AtPose A p-A) (Placeable A grey) (Placeable A red) (Block B) (Pose B p-B) (AtPose B p-B) (Placeable B grey) (Placeable B red) (Region red) (Region red) (Robot r0) (CanMove r0) (HandEmpty r0) (Conf q-r0) (AtConf r0 q-r0))
  (:goal (and (or (In A red)) (or (In B red)) (AtConf r0 q-r0)))
  (:metric minimize (total-cost)))
