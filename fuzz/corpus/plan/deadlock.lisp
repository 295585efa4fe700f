(wait-for (make-fluent :value nil))
(par (wait-for (make-fluent)) (fail "and"))
