;;;; What the planning loop hands back: the transformed plan as text a plan file can hold, and
;;;; its report as JSON.

(defun %rate-text (summary)
  (format nil "mean ~,2f s, success ~a%" (getf summary :mean-duration)
          (%percent (getf summary :success-rate))))

(defun transformed-plan-text (report)
  "The forms that make a plan file's plan the one REPORT found: a replace-task-code per
replacement, each after a comment naming its rule and flaw; the empty string when the planner
changed nothing. Appended to the plan's file, `rpl run` projects what the planner projected."
  (let ((replacements (getf report :replacements)))
    (if (null replacements)
        ""
        (with-output-to-string (s)
          (format s "~%;;; Transformed by the planner, over seeds 1 to ~d:~%;;;   ~a before,~%;;;   ~a after.~%"
                  (getf report :seeds) (%rate-text (getf report :original))
                  (%rate-text (getf report :best)))
          (dolist (r replacements)
            (format s "~%;; ~a, fixing ~a at task ~a~%" (getf r :rule) (getf r :flaw)
                    (getf r :task))
            (format s "(replace-task-code~% '~s~% '~s~% :matching '~s)~%"
                    (getf r :path) (getf r :code) (getf r :matching)))))))

;;; JSON: plists become objects, other lists arrays, keywords and symbols strings; code (paths,
;;; forms, bindings) is written as its printed text.
(defparameter %*report-code-keys* '(:path :code :matching :bindings))

;;; Keys whose values are lists, written as arrays when empty (nil elsewhere is null).
(defparameter %*report-list-keys*
  '(:replacements :iterations :flaws :candidates :durations :statuses :messages :warnings :tasks
    :classes :runs))

(defun %json-string (text stream)
  (write-char #\" stream)
  (dotimes (i (length text))
    (let ((c (char text i)))
      (case c
        (#\" (write-string "\\\"" stream))
        (#\\ (write-string "\\\\" stream))
        (#\Newline (write-string "\\n" stream))
        (t (if (< (char-code c) 32)
               (format stream "\\u~4,'0x" (char-code c))
               (write-char c stream))))))
  (write-char #\" stream))

(defun %plist-p (x)
  (and (consp x) (keywordp (car x)) (evenp (length x))
       (do ((p x (cddr p))) ((null p) t) (unless (keywordp (car p)) (return nil)))))

(defun %write-json (x stream)
  (cond ((eq x t) (write-string "true" stream))
        ((null x) (write-string "null" stream))
        ((integerp x) (format stream "~d" x))
        ((realp x) (format stream "~,6f" x))
        ((stringp x) (%json-string x stream))
        ((symbolp x) (%json-string (string-downcase (symbol-name x)) stream))
        ((%plist-p x)
         (write-char #\{ stream)
         (do ((p x (cddr p)) (first t nil)) ((null p))
           (unless first (write-char #\, stream))
           (%json-string (string-downcase (symbol-name (car p))) stream)
           (write-char #\: stream)
           (cond ((member (car p) %*report-code-keys*)
                  (%json-string (prin1-to-string (cadr p)) stream))
                 ((and (null (cadr p)) (member (car p) %*report-list-keys*))
                  (write-string "[]" stream))
                 (t (%write-json (cadr p) stream))))
         (write-char #\} stream))
        ((consp x)
         (write-char #\[ stream)
         (do ((p x (cdr p)) (first t nil)) ((atom p))
           (unless first (write-char #\, stream))
           (%write-json (car p) stream))
         (write-char #\] stream))
        (t (%json-string (prin1-to-string x) stream))))

(defun planning-report-json (report)
  "REPORT, as plan-transformationally returns it, as a JSON object's text."
  (with-output-to-string (s) (%write-json report s)))
