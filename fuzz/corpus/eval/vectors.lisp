(let ((v (make-array 5 :initial-element 0)))
  (setf (aref v 2) 'x) (list v (length v) (vector 1 2 3) (coerce '(1 2) 'vector)))
