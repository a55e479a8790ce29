(define (stream blocksworld))
