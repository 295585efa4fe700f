(defvar *go* (make-fluent :value nil))
(par (with-task-suspended (t) (wait-duration 1)) (setf (value *go*) t))
(sim-time)
