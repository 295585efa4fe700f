(multiple-value-bind (q r) (floor 17 5) (list q r (truncate -7 2) (mod -7 2) (rem -7 2) (values 1 2 3)))
