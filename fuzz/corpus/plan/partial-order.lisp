(partial-order ((:tag a (wait-duration 2)) (:tag b 'b)) (:order a b))
