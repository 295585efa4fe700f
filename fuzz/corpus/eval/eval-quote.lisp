(list (eval '(+ 1 2)) 'a '#'car #'car (quote (1 . 2)) (symbol-function 'car))
