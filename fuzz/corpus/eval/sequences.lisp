(list (sort (list 3 1 2) #'<) (remove-if #'oddp '(1 2 3 4)) (find 3 '(1 2 3)) (position #\b "abc")
      (reduce #'+ '(1 2 3 4) :initial-value 10) (mapcar #'list '(1 2) '(a b)) (every #'numberp '(1 2)))
