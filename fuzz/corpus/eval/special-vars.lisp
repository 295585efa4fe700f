(defvar *depth* 0)
(defun show () *depth*)
(list (let ((*depth* 5)) (show)) (show))
