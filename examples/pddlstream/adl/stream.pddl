(define (stream adl))
