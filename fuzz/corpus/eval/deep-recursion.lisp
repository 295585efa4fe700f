(defun deep (n) (if (= n 0) 0 (+ 1 (deep (- n 1)))))
(deep 9000)
