(define (stream kitchen-2d)
  (:stream sample-pose
    :inputs (?b - block ?r - region)
    :domain (Placeable ?b ?r)
    :outputs (?p - pose)
    :certified (and (Pose ?b ?p) (Contained ?b ?p ?r)))
  (:stream inverse-kinematics
    :inputs (?b - block ?p - pose)
    :domain (Pose ?b ?p)
    :outputs (?q - conf)
    :certified (and (Conf ?q) (Kin ?b ?p ?q)))
  (:stream plan-motion
    :inputs (?q1 ?q2 - conf)
    :domain (and (Conf ?q1) (Conf ?q2))
    :outputs (?t - traj)
    :certified (Motion ?q1 ?t ?q2))
  (:stream test-region
    :inputs (?b - block ?p - pose ?r - region)
    :domain (and (Pose ?b ?p) (Placeable ?b ?r))
    :certified (Contained ?b ?p ?r))
  (:stream test-cfree
    :inputs (?b1 - block ?p1 - pose ?b2 - block ?p2 - pose)
    :domain (and (Pose ?b1 ?p1) (Pose ?b2 ?p2))
    :certified (CFree ?b1 ?p1 ?b2 ?p2))
  (:function (Distance ?q1 ?q2 - conf)
    (and (Conf ?q1) (Conf ?q2))))
