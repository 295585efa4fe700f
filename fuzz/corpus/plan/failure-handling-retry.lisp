(defvar *tries* 0)
(with-failure-handling ((plan-failure (e) (declare (ignore e)) (when (< *tries* 3) (retry))))
  (incf *tries*)
  (fail "attempt ~a" *tries*))
