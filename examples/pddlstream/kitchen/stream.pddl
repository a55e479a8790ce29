; The kitchen's samplers: what each needs and what its outputs satisfy.
(define (stream kitchen2d)
  (:stream sample-motion
    :inputs (?gr ?p ?p2)
    :domain (and (IsGripper ?gr) (IsPose ?gr ?p) (IsPose ?gr ?p2))
    :fluents (AtPose Grasped)
    :outputs (?u)
    :certified (and (Motion ?gr ?p ?p2 ?u) (IsControl ?u)))
  (:stream sample-push
    :inputs (?gr ?b ?p3 ?p4)
    :domain (and (IsGripper ?gr) (IsBlock ?b) (IsPose ?b ?p3) (IsPose ?b ?p4))
    :outputs (?p ?p2 ?u)
    :certified (and (CanPush ?gr ?p ?p2 ?b ?p3 ?p4 ?u) (IsPose ?gr ?p) (IsPose ?gr ?p2)))
  (:stream sample-pour
    :inputs (?gr ?c ?k ?p2)
    :domain (and (IsGripper ?gr) (IsPourable ?c) (IsCup ?k) (IsPose ?k ?p2))
    :outputs (?g ?p ?u)
    :certified (and (CanPour ?gr ?p ?c ?g ?k ?p2 ?u) (IsPose ?gr ?p) (IsGrasp ?c ?g)))
  (:stream sample-stack
    :inputs (?c ?b ?p2)
    :domain (and (Stackable ?c ?b) (IsPose ?b ?p2))
    :outputs (?p)
    :certified (and (BlockSupport ?c ?p ?b ?p2) (IsPose ?c ?p)))
  (:stream sample-grasp-ctrl
    :inputs (?gr ?c ?p2 ?g)
    :domain (and (IsGripper ?gr) (IsPose ?c ?p2) (IsGrasp ?c ?g))
    :outputs (?p ?u)
    :certified (and (CanGrasp ?gr ?p ?c ?p2 ?g ?u) (IsPose ?gr ?p) (IsControl ?u)))
  (:stream sample-grasp-stirrer
    :inputs (?s)
    :domain (IsStirrer ?s)
    :outputs (?g)
    :certified (IsGrasp ?s ?g))
  (:stream sample-grasp-cup
    :inputs (?c)
    :domain (IsCup ?c)
    :outputs (?g)
    :certified (IsGrasp ?c ?g))
  (:stream sample-fill
    :inputs (?gr ?c ?g)
    :domain (and (IsGripper ?gr) (IsCup ?c) (IsGrasp ?c ?g))
    :outputs (?p)
    :certified (and (BelowFaucet ?gr ?p ?c ?g) (IsPose ?gr ?p)))
  (:stream sample-scoop
    :inputs (?gr ?s ?k ?p3)
    :domain (and (IsGripper ?gr) (IsSpoon ?s) (IsCup ?k) (IsPose ?k ?p3))
    :outputs (?p ?p2 ?g ?u)
    :certified (and (CanScoop ?gr ?p ?p2 ?s ?g ?k ?p3 ?u) (IsPose ?gr ?p) (IsPose ?gr ?p2)
                    (IsGrasp ?s ?g)))
  (:stream sample-dump
    :inputs (?gr ?s ?g ?k ?p2)
    :domain (and (IsGripper ?gr) (IsSpoon ?s) (IsGrasp ?s ?g) (IsCup ?k) (IsPose ?k ?p2))
    :outputs (?p ?p3 ?u)
    :certified (and (CanDump ?gr ?p ?p3 ?s ?g ?k ?p2 ?u) (IsPose ?gr ?p) (IsPose ?gr ?p3)))
  (:stream sample-stir
    :inputs (?gr ?s ?g ?k ?p2)
    :domain (and (IsGripper ?gr) (IsStirrer ?s) (IsGrasp ?s ?g) (IsCup ?k) (IsPose ?k ?p2))
    :outputs (?p ?u)
    :certified (and (CanStir ?gr ?p ?s ?g ?k ?p2 ?u) (IsPose ?gr ?p))))
