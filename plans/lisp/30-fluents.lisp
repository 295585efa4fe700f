;;; Fluents and fluent networks.

(defun make-fluent (&key name value traced)
  "A fluent holding VALUE. With :traced t, each change is recorded in the run's trace."
  (%make-fluent name value traced))

(defsetf value %set-fluent-value)

(defun wait-for (fluent &key timeout)
  "Waits until FLUENT's value is non-nil and returns it; nil if TIMEOUT seconds pass first."
  (%wait-for fluent timeout))

(defmacro whenever ((fluent) &body body)
  "Runs BODY now if FLUENT is non-nil, then again each time it is changed or pulsed while
non-nil. It never ends by itself: use it inside pursue."
  (let ((fl (gensym "fluent")) (seen (gensym "seen")))
    `(let ((,fl ,fluent) (,seen -1))
       (loop
         (setq ,seen (%wait-for-pulse ,fl ,seen))
         (when (value ,fl) ,@body)))))

(defun fl-and (&rest fluents) (apply #'fl-funcall (lambda (&rest vs) (every #'identity vs)) fluents))
(defun fl-or (&rest fluents) (apply #'fl-funcall (lambda (&rest vs) (some #'identity vs)) fluents))
(defun fl-not (fluent) (fl-funcall #'not fluent))
(defun fl< (a b) (fl-funcall #'< a b))
(defun fl> (a b) (fl-funcall #'> a b))
(defun fl= (a b) (fl-funcall #'= a b))
