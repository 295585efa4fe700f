(defun f (a &optional (b 2 bp) &rest r &key (k 5) &allow-other-keys) (list a b bp r k))
(list (f 1) (f 1 3 :k 9 :z 1) (apply #'f 1 2 '(:k 3)))
