(defmacro def-adder (name n) `(defun ,name (x) (+ x ,n)))
(def-adder add5 5)
(list (add5 1) `(a ,@(list 1 2) ,(+ 1 2) . tail) (macroexpand-1 '(def-adder f 2)))
