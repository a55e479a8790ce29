(define (stream peg_in_drawer)
  (:stream grips
    :inputs (?o - thing)
    :domain (Loose ?o)
    :outputs (?g - grip)
    :certified (GripOf ?o ?g))
  (:stream reach
    :inputs (?o - thing ?p - pose ?g - grip)
    :domain (and (PoseOf ?o ?p) (GripOf ?o ?g))
    :outputs (?q - config ?t - path)
    :certified (and (Config ?q) (Path ?t) (Reach ?q ?t ?o ?g ?p)))
  (:stream transit
    :inputs (?q1 ?q2 - config)
    :domain (and (Config ?q1) (Config ?q2))
    :fluents (Located)
    :outputs (?t - path)
    :certified (and (Path ?t) (Transit ?q1 ?t ?q2)))
  (:stream transfer
    :inputs (?q1 ?q2 - config ?o - thing ?g - grip)
    :domain (and (Config ?q1) (Config ?q2) (GripOf ?o ?g))
    :fluents (Located)
    :outputs (?t - path)
    :certified (and (Path ?t) (Transfer ?q1 ?t ?q2 ?o ?g)))
  (:stream above-drawer
    :inputs (?o - thing ?g - grip ?d - thing ?pd - pose)
    :domain (and (GripOf ?o ?g) (Receptacle ?d) (PoseOf ?d ?pd))
    :outputs (?q - config)
    :certified (and (Config ?q) (AboveDrawer ?o ?g ?q ?d ?pd stow-policy)))
  (:stream landing
    :inputs (?o - thing ?d - thing ?pd - pose)
    :domain (and (Loose ?o) (Receptacle ?d) (PoseOf ?d ?pd))
    :outputs (?p - pose)
    :certified (and (PoseOf ?o ?p) (Landing ?o ?d ?pd ?p))))
