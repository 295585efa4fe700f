(defvar *door* (make-fluent :name 'door :value nil))
(par (progn (wait-for *door*) (value *door*))
     (progn (wait-duration 1) (setf (value *door*) 'open)))
