(define-condition cup-slipped (manipulation-failure) ())
(handler-case (top-level (fail 'cup-slipped)) (cup-slipped () 'caught))
(par (fail 'cup-slipped) (wait-duration 1))
