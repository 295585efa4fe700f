(par (wait-duration 1) (progn (wait-duration 2) 'b) 'c)
(seq 1 (par) 2)
