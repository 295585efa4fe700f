(list (+ 1 2.5) (* 1000000 1000000) (expt 2 10) (sqrt 2.0) (max 1 5 3) (abs -4) (/ 10 4)
      (float 1) (round 2.5) (ash 1 40) (logand 12 10) (parse-integer "123") (- 0.0) (/ 1.0 3))
