(flet ((sq (x) (* x x))) (sq (sq 3)))
