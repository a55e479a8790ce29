(define (stream wild)
  (:stream sample-split
    :outputs (?s)
    :certified (Split ?s))
  (:stream compute-split
    :inputs (?c0 ?s)
    :domain (and (Carrot ?c0) (Split ?s))
    :outputs (?c1 ?c2)
    :certified (and (Carrot ?c1) (Carrot ?c2) (Cut ?c0 ?s ?c1 ?c2)))
  (:function (SplitCost ?c0 ?s)
    (and (Carrot ?c0) (Split ?s))))
