(macrolet ((twice (x) `(progn ,x ,x))) (let ((n 0)) (twice (incf n)) n))
