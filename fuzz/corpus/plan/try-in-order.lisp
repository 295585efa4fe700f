(try-in-order (fail "first") (progn (wait-duration 1) 'second) 'third)
(try-all (fail "a") 'b)
