(define (stream blocksworld-derived))
