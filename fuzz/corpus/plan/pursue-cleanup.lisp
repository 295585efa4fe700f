(defvar *log* nil)
(pursue (unwind-protect (progn (wait-duration 5) 'slow) (push 'cleanup *log*))
        (progn (wait-duration 2) 'fast))
*log*
