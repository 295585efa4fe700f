(defstruct point x (y 0))
(let ((p (make-point :x 1))) (setf (point-y p) 2) (list (point-x p) (point-y p) (point-p p)))
