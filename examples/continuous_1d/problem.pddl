; Move both blocks into the goal interval, where a third one sits in the middle.
(define (problem line-1) (:domain line-world)
  (:objects a b c pa pb pc floor goal)
  (:init (Block a) (Block b) (Block c) (Region floor) (Region goal)
         (Pose a pa) (Pose b pb) (Pose c pc) (AtPose a pa) (AtPose b pb) (AtPose c pc)
         (HandEmpty))
  (:goal (and (In a goal) (In b goal))))
