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
non-nil. Changes and pulses made while BODY runs are merged into one more run; to run BODY
once per pulse, watch (fl-pulsed F :handle-missed-pulses :always). It never ends by itself:
use it inside pursue."
  (let ((fl (gensym "fluent")) (seen (gensym "seen")))
    `(let ((,fl ,fluent) (,seen -1))
       (loop
         (setq ,seen (%wait-for-pulse ,fl ,seen))
         (when (value ,fl) ,@body)))))

(defun fl-funcall (fn &rest args)
  "A fluent whose value is FN applied to the values of ARGS (fluents or plain values),
recomputed on every read. As in CRAM, with no fluent among ARGS it is FN's plain value."
  (if (some #'fluent-p args)
      (apply #'%fluent-network fn args)
      (apply fn args)))

(defun fl-apply (fn arg &rest more-args)
  "CRAM's fl-apply: a fluent whose value is FN called with the values of all arguments but the
last and, as one last argument, the list of the values of the last argument's elements. Its
inputs are the fluents among them. A fluent even when none is (as in CRAM)."
  (let* ((args (cons arg more-args))
         (leading (butlast args))
         (items (car (last args)))
         (%leading (length leading)))
    (unless (listp items) (error 'type-error :format-control "fl-apply: the last argument ~s is not a list"
                                 :format-arguments (list items)))
    (apply #'%fluent-network
           (lambda (&rest values)
             (apply fn (append (butlast values (- (length values) %leading))
                               (list (nthcdr %leading values)))))
           (append leading items))))

(defun fl-pulsed (fluent &key (handle-missed-pulses :once))
  "A fluent that is true once for pulses (changes and pulses) of FLUENT, as CRAM's: with
:once (the default), one reading is true for all pulses not yet read, those made before it
was made included; :never ignores those made before it; :always is true for one reading per
pulse. Reading it uses the pulses up, so give each reader its own."
  (%fl-pulsed fluent handle-missed-pulses))

(defun fl-value-changed (fluent &key (test #'eql) (key #'identity))
  "A fluent that is true when FLUENT's value (through KEY) differs, by TEST, from the one seen
at the last true reading (at first, the one when it was made)."
  (unless (fluent-p fluent)
    (error 'type-error :format-control "fl-value-changed: ~s is not a fluent"
                       :format-arguments (list fluent)))
  (let ((%seen (funcall key (value fluent))))
    (%fluent-network (lambda (v)
                       (let ((now (funcall key v)))
                         (unless (funcall test now %seen)
                           (setq %seen now)
                           t)))
                     fluent)))

(defun fl-and (&rest fluents) (apply #'fl-funcall (lambda (&rest vs) (every #'identity vs)) fluents))
(defun fl-or (&rest fluents) (apply #'fl-funcall (lambda (&rest vs) (some #'identity vs)) fluents))
(defun fl-not (fluent) (fl-funcall #'not fluent))
(defun fl< (a b) (fl-funcall #'< a b))
(defun fl> (a b) (fl-funcall #'> a b))
(defun fl= (a b) (fl-funcall #'= a b))

(defmacro def-cpl-parameter (name &optional value doc)
  "CRAM's def-cpl-parameter: a global parameter NAME kept in a traced fluent named NAME. NAME
reads its value and (setf NAME V) changes it, so every change enters the trace; the fluent
itself is hidden (use a variable holding a fluent for whenever and fluent networks)."
  (let ((holder (intern (format nil "%cpl-parameter-~a" (symbol-name name)))))
    `(progn
       (defparameter ,holder (make-fluent :name ',name :value ,value :traced t) ,@(and doc (list doc)))
       (define-symbol-macro ,name (value ,holder))
       ',name)))
