(handler-case (/ 1 0)
  (division-by-zero (c) (format nil "caught: ~a" c))
  (error (c) (list 'other c)))
