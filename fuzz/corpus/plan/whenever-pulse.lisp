(defvar *p* (make-fluent :name 'p :value t))
(defvar *n* 0)
(pursue (whenever ((fl-pulsed *p* :handle-missed-pulses :always)) (incf *n*))
        (progn (pulse *p*) (wait-duration 1) (pulse *p*) (wait-duration 1) *n*))
