(define (problem p) (:domain tidy) ; ÿ
