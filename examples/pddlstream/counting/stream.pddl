; Two routes to more integers, one of them never large: the planner learns which.
(define (stream counting)
  (:stream increment
    :inputs (?x1)
    :domain (Integer ?x1)
    :outputs (?x2)
    :certified (Integer ?x2))
  (:stream decrement
    :inputs (?x1)
    :domain (Integer ?x1)
    :outputs (?x2)
    :certified (Integer ?x2))
  (:stream test-large
    :inputs (?x)
    :domain (Integer ?x)
    :certified (Large ?x))
  (:stream test-small
    :inputs (?x)
    :domain (Integer ?x)
    :certified (Small ?x)))
