(list (apply #'+ 1 2 '(3 4)) (funcall (function car) '(x)) (mapcan (lambda (x) (list x x)) '(1 2)))
