(let ((fs nil)) (dotimes (i 5) (let ((j i)) (push (lambda () (* j j)) fs))) (mapcar #'funcall fs))
