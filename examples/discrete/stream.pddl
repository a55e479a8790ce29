(define (stream grid-delivery)
  (:stream find-path
    :inputs (?from ?to - place)
    :domain (and (Place ?from) (Place ?to))
    :outputs (?p - path)
    :certified (and (Route ?p) (Path ?from ?p ?to)))
  (:function (Length ?p - path) (Route ?p)))
