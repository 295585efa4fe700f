(defun two (a b) (list a b))
(two 1)
