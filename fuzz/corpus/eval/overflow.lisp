(list (* 2305843009213693951 2) (ash 1 100) (expt 10 30) (1+ most-positive-fixnum))
