; Two routes certify that a pose lies in a region: sample it there (sample-region), or take a pose
; sampled for another region and test it (test-region).
(define (stream continuous-tamp)
  (:stream sample-region
    :inputs (?b - block ?s - region)
    :domain (Placeable ?b ?s)
    :outputs (?p - pose)
    :certified (and (Pose ?b ?p) (Contain ?b ?p ?s)))
  (:stream sample-grasp
    :inputs (?b - block)
    :domain (Block ?b)
    :outputs (?g - grasp)
    :certified (Grasp ?b ?g))
  (:stream inverse-kinematics
    :inputs (?b - block ?p - pose ?g - grasp)
    :domain (and (Pose ?b ?p) (Grasp ?b ?g))
    :outputs (?q - conf)
    :certified (and (Conf ?q) (Kin ?b ?q ?p ?g)))
  (:stream plan-motion
    :inputs (?q1 ?q2 - conf)
    :domain (and (Conf ?q1) (Conf ?q2))
    :outputs (?t - traj)
    :certified (and (Traj ?t) (Motion ?q1 ?t ?q2)))
  (:stream test-cfree
    :inputs (?b1 - block ?p1 - pose ?b2 - block ?p2 - pose)
    :domain (and (Pose ?b1 ?p1) (Pose ?b2 ?p2))
    :certified (CFree ?b1 ?p1 ?b2 ?p2))
  (:stream test-region
    :inputs (?b - block ?p - pose ?s - region)
    :domain (and (Pose ?b ?p) (Placeable ?b ?s))
    :certified (Contain ?b ?p ?s))
  (:function (Dist ?q1 ?q2 - conf)
    (and (Conf ?q1) (Conf ?q2))))
