;;; Plan failures: the condition hierarchy plans signal and handle. Plans extend it with
;;; define-condition, e.g. (define-condition cup-slipped (manipulation-failure) ()).
;;; Every failure remembers the path of the task it was made in, and its message names it.

(defun %failure-text (c)
  (let ((control (condition-slot c :format-control)))
    (if control
        (apply #'format nil control (condition-slot c :format-arguments))
        (string-downcase (symbol-name (type-of c))))))

;; As in CRAM, a plan failure is a serious condition but not an error: handler-case's error
;; clauses and ignore-errors let it pass, so only plan-failure handlers (with-failure-handling)
;; decide about it. A Lisp error that ends a task still reaches the parent, as a task-error.
(define-condition plan-failure (serious-condition)
  ((task-path :initarg :task-path :reader failure-task-path :initform (current-task-path)))
  (:report (lambda (c s)
             (format s "~a~@[ (in task ~s)~]" (%failure-text c) (%trace-form (failure-task-path c))))))

;; A Lisp error that ended a task, as its parent sees it: a plan failure that keeps the error.
(define-condition task-error (plan-failure)
  ((original :initarg :original :reader task-error-original))
  (:report (lambda (c s)
             (format s "~a (in task ~s)" (task-error-original c)
                     (%trace-form (failure-task-path c))))))

(defun %task-error (original path)
  (make-condition 'task-error :original original :task-path path))

;; try-all and try-in-order when every alternative failed.
(define-condition composite-failure (plan-failure)
  ((failures :initarg :failures :reader composite-failures))
  (:report (lambda (c s)
             (format s "all ~d alternatives failed: ~{~a~^; ~}"
                     (length (composite-failures c)) (composite-failures c)))))

(defun %composite-failure (failures)
  (make-condition 'composite-failure :failures failures))

;; A process module that failed other than by a plan failure of its own: a Lisp error (kept as
;; ORIGINAL) or a C++ exception. Its message names the module, as its task-path names the task.
(define-condition process-module-failure (plan-failure)
  ((module :initarg :module :initform nil :reader failure-module)
   (original :initarg :original :initform nil :reader process-module-original)))
;; (pm-execute MODULE ACTION :timeout SECONDS) when the module had not answered in time.
(define-condition process-module-timeout (process-module-failure)
  ((timeout :initarg :timeout :initform nil :reader failure-timeout)))

(define-condition navigation-failure (plan-failure)
  ((reason :initarg :reason :initform nil :reader failure-reason)))
(define-condition perception-failure (plan-failure)
  ((reason :initarg :reason :initform nil :reader failure-reason)))
(define-condition manipulation-failure (plan-failure)
  ((reason :initarg :reason :initform nil :reader failure-reason)))

;; fail is a native (task_natives.cpp), so that an unhandled failure is reported at the
;; plan's own call of fail rather than inside this file.

;; (with-failure-handling ((TYPE (VAR) HANDLER...) ...) BODY...): runs BODY; a failure of a
;; TYPE runs its HANDLER, in which (retry) runs BODY again and (return V) returns V. A handler
;; that ends normally lets the failure go on. As in CRAM, a task-error (a child's Lisp error)
;; goes first to a clause for its original error's type, which sees the original; and only the
;; handlers see this return: a (return V) in BODY still leaves the block nil around the whole
;; form (a dolist's, say).
(defmacro with-failure-handling (clauses &body body)
  (let* ((again (gensym "retry")) (failure (gensym "failure")) (arg (gensym "arg"))
         (done (gensym "wfh")) (types (mapcar #'car clauses)))
    `(block ,done
       (let ((,again (list nil)))
         (%while t
           (catch ,again
             (let ((,failure (handler-case (return-from ,done (progn ,@body))
                               ,@(mapcar (lambda (type) `(,type (c) c))
                                         (remove-duplicates
                                          (append types (and clauses '(task-error))))))))
               (multiple-value-bind (k ,arg) (%failure-clause ,failure ',types)
                 (return-from ,done
                   (block nil
                     (flet ((retry () (throw ,again nil)))
                       (case k
                         ,@(let ((i -1))
                             (mapcar (lambda (clause)
                                       `(,(incf i)
                                         (let ((,(or (car (cadr clause)) (gensym "ignored")) ,arg))
                                           ,@(cddr clause))))
                                     clauses))))
                     (error ,failure)))))))))))

;; Which of TYPES handles FAILURE, and with what: a task-error's original error goes to the
;; first clause for its type; else the first clause for the failure's own type. Nil if none.
(defun %failure-clause (failure types)
  (let* ((original (and (typep failure 'task-error) (task-error-original failure)))
         (k (and original (position-if (lambda (type) (typep original type)) types))))
    (if k
        (values k original)
        (values (position-if (lambda (type) (typep failure type)) types) failure))))

;; (with-retry-counters ((NAME N) ...) BODY...): in BODY, (do-retry NAME FORMS...) runs FORMS
;; (typically (retry)) at most N times in all.
(defmacro with-retry-counters (counters &body body)
  `(let ,(mapcar (lambda (c) (list (car c) (cadr c))) counters)
     ,@body))

(defmacro do-retry (counter &body forms)
  `(when (> ,counter 0)
     (setq ,counter (- ,counter 1))
     ,@forms))
