(define (stream coffee)
  (:stream sample-grasp
    :inputs (?o - obj)
    :domain (Movable ?o)
    :outputs (?g - grasp)
    :certified (Grasp ?o ?g))
  (:stream inverse-kinematics
    :inputs (?o - obj ?p - pose ?g - grasp)
    :domain (and (Pose ?o ?p) (Grasp ?o ?g))
    :outputs (?q - conf ?t - traj)
    :certified (and (Conf ?q) (Traj ?t) (Kin ?q ?t ?o ?g ?p)))
  (:stream plan-free-motion
    :inputs (?q1 ?q2 - conf)
    :domain (and (Conf ?q1) (Conf ?q2))
    :fluents (AtPose)
    :outputs (?t - traj)
    :certified (and (Traj ?t) (FreeMotion ?q1 ?t ?q2)))
  (:stream plan-holding-motion
    :inputs (?q1 ?q2 - conf ?o - obj ?g - grasp)
    :domain (and (Conf ?q1) (Conf ?q2) (Grasp ?o ?g))
    :fluents (AtPose)
    :outputs (?t - traj)
    :certified (and (Traj ?t) (HoldingMotion ?q1 ?t ?q2 ?o ?g)))
  (:stream sample-pre-insert
    :inputs (?o - obj ?g - grasp ?h - obj ?ph - pose)
    :domain (and (Grasp ?o ?g) (Inserts ?o ?h) (Pose ?h ?ph))
    :outputs (?q - conf)
    :certified (and (Conf ?q) (PreInsert ?o ?g ?q ?h ?ph insert-policy)))
  (:stream predict-insertion
    :inputs (?o - obj ?h - obj ?ph - pose)
    :domain (and (Inserts ?o ?h) (Pose ?h ?ph))
    :outputs (?p - pose)
    :certified (and (Pose ?o ?p) (Insertion ?o ?h ?ph ?p)))
  (:stream sample-pre-close
    :inputs (?h - obj ?ph - pose)
    :domain (and (Lidded ?h) (Pose ?h ?ph))
    :outputs (?q - conf)
    :certified (and (Conf ?q) (PreClose ?h ?ph ?q close-policy))))
