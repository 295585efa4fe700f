(let ((h (make-hash-table))) (dotimes (i 1000) (setf (gethash i h) (* i i))) (gethash 999 h))
