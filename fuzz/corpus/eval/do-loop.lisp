(do ((i 0 (1+ i)) (acc nil (cons i acc))) ((= i 5) (nreverse acc)))
