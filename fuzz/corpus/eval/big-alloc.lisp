(let ((l nil)) (dotimes (i 100000) (push (make-string 100) l)) (length l))
