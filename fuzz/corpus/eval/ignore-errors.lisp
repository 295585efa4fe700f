(multiple-value-bind (v c) (ignore-errors (car 5)) (list v (format nil "~a" c)))
