(list (loop for x across #(1 2 3 4) sum x)
      (loop for x in '(a b c) for i from 0 collect (cons i x))
      (loop for i from 0 below 5 do (print i) finally (return 'done)))
