;;; Plan forms (CRAM's names). Each child form runs as its own task, named by its place in the
;;; form, e.g. (par 0), so task paths stay the same from one run of a plan to the next.

;; The trace's and the task paths' view of plan data: a designator by its name, or else by its
;; description, e.g. (a location (to reach) (object cup-1)); fluents by their names; everything
;; else as it is. Nothing in it depends on creation order, so paths are stable between runs.
(defun %trace-form (x)
  (cond ((and (fboundp 'designator-p) (designator-p x))
         (or (desig-prop-value x 'name)
             (list* (if (eq (designator-class x) 'object) 'an 'a) (designator-class x)
                    (%trace-form (designator-description x)))))
        ((fluent-p x) (or (fluent-name x) 'fluent))
        ((consp x) (let ((out nil) (p x))
                     (loop while (consp p) do (push (%trace-form (car p)) out) (setq p (cdr p)))
                     (let ((l (nreverse out))) (if p (append l (%trace-form p)) l))))
        (t x)))

(defun %child-names (kind n)
  (loop for i below n collect (list kind i)))

(defmacro %children (mode kind forms)
  `(%run-children ,mode ',(%child-names kind (length forms))
                  (list ,@(mapcar (lambda (f) `(lambda () ,f)) forms))
                  ',forms nil))

(defmacro seq (&body forms)
  "Runs FORMS one after another, each as a task; the first failure fails the seq."
  `(%children :seq seq ,forms))
(defmacro par (&body forms)
  "Runs FORMS as parallel tasks; the first to fail evaporates the others and fails the par."
  `(%children :par par ,forms))
(defmacro pursue (&body forms)
  "Runs FORMS as parallel tasks until the first ends; the others evaporate."
  `(%children :pursue pursue ,forms))
(defmacro try-all (&body forms)
  "Runs FORMS as parallel tasks until one succeeds; if all fail, a composite-failure."
  `(%children :try-all try-all ,forms))
(defmacro try-in-order (&body forms)
  "Tries FORMS one after another until one succeeds; if all fail, a composite-failure."
  `(%children :try-in-order try-in-order ,forms))

(defmacro par-loop ((var list) &body body)
  "Runs BODY as a parallel task for each element of LIST, bound to VAR."
  (let ((items (gensym "items")))
    `(let ((,items ,list))
       (%run-children :par (%child-names 'par-loop (length ,items))
                      (mapcar (lambda (,var) (lambda () ,@body)) ,items)
                      (make-list (length ,items) :initial-element '(progn ,@body))
                      nil))))

(defmacro try-each-in-order ((var list) &body body)
  "Runs BODY with VAR bound to each element of LIST in turn, each run a task, until one
succeeds; its value is the form's. All failing, or LIST empty: a composite-failure."
  (let ((items (gensym "items")))
    `(let ((,items ,list))
       (%run-children :try-in-order (%child-names 'try-each-in-order (length ,items))
                      (mapcar (lambda (,var) (lambda () ,@body)) ,items)
                      (make-list (length ,items) :initial-element '(progn ,@body))
                      nil))))

;; Inside with-tags, (:tag NAME FORMS...) becomes (%run-tag VAR 'NAME (lambda () FORMS...)
;; 'CODE): it runs FORMS as a task named (tagged NAME), which the task object in VAR stands
;; for. VAR is a variable of its own, not NAME: this Lisp is a Lisp-1, so binding NAME would
;; hide a function of that name (a tag named perceive calling perceive). NAME refers to the
;; task object where a task is expected instead: in (:order A B), (tag-task NAME), the first
;; argument of suspend, wake-up, status, task-dead, task-object-path, with-task-suspended.
(defparameter *task-argument-operators* '(suspend wake-up status task-dead task-object-path))

(defun %tag-variable (name) (intern (format nil "%tag-~a" (symbol-name name))))

(defun %tag-form-p (form)
  (and (consp form) (eq (car form) :tag) (consp (cdr form)) (symbolp (cadr form))))

(defun %tag-step-p (form)
  (and (consp form) (eq (car form) '%run-tag)))

(defun %run-tag (object name thunk code)
  (%run-children :seq (list (list 'tagged name)) (list thunk) (list code) (list object)))

(defmacro tag-task (name)
  "Inside with-tags, the task object of the tag NAME."
  (error "tag-task: ~s is not a tag of an enclosing with-tags" name))

;; FORM with its tags run as tasks and the names in TAGS, where a task is expected, replaced
;; by their objects' variables.
(defun %expand-tags (form tags)
  (flet ((ref (x) (if (and (symbolp x) (member x tags)) (%tag-variable x) x)))
    (cond ((atom form) form)
          ((eq (car form) 'quote) form)
          ((%tag-form-p form)
           (let ((forms (mapcar (lambda (f) (%expand-tags f tags)) (cddr form))))
             `(%run-tag ,(%tag-variable (cadr form)) ',(cadr form) (lambda () ,@forms)
                        '(progn ,@forms))))
          ((and (eq (car form) 'tag-task) (consp (cdr form)) (member (cadr form) tags))
           (%tag-variable (cadr form)))
          (t (let ((p (cond ((and (member (car form) *task-argument-operators*) (consp (cdr form)))
                             (list* (car form) (ref (cadr form)) (cddr form)))
                            ((and (eq (car form) :order) (consp (cdr form)) (consp (cddr form))
                                  (null (cdddr form)))
                             (list :order (ref (cadr form)) (ref (caddr form))))
                            ((and (eq (car form) 'with-task-suspended) (consp (cdr form))
                                  (consp (cadr form)))
                             (list* (car form) (cons (ref (car (cadr form))) (cdr (cadr form)))
                                    (cddr form)))
                            (t form)))
                   (out nil))
               (loop while (consp p) do (push (%expand-tags (car p) tags) out) (setq p (cdr p)))
               (let ((l (nreverse out))) (if p (append l p) l)))))))

;; The names of the tags in FORM, however deep, first appearance first.
(defun %tag-names (form)
  (let ((names nil))
    (labels ((walk (f)
               (cond ((atom f))
                     ((eq (car f) 'quote))
                     (t (when (and (%tag-form-p f) (not (member (cadr f) names)))
                          (push (cadr f) names))
                        (loop while (consp f) do (walk (car f)) (setq f (cdr f)))))))
      (walk form))
    (nreverse names)))

(defmacro with-tags (&body body)
  "Runs BODY; each (:tag NAME FORMS...) in it runs FORMS as a task named (tagged NAME). As in
CRAM, each tag has a task object, made before its task is: NAME stands for it in (:order A B),
(tag-task NAME) and as the task argument of suspend, wake-up, status, task-dead,
task-object-path and with-task-suspended. A tag run again rebinds its object to the new task."
  (let ((tags (%tag-names body)))
    `(let ,(mapcar (lambda (name) `(,(%tag-variable name) (%make-task-object ',name))) tags)
       ,@(mapcar (lambda (f) (%expand-tags f tags)) body))))

;; (:order BEFORE AFTER): AFTER (a task object) starts only once BEFORE has ended, or, if BEFORE
;; is a fluent, once it has been pulsed (as in CRAM).
(defun %order (before after)
  (unless (task-object-p after)
    (error 'type-error :format-control "partial-order: (:order BEFORE AFTER) with AFTER ~s, which is not a task (a with-tags tag)"
                       :format-arguments (list after)))
  (%add-task-constraint after
                        (cond ((task-object-p before) (task-dead before))
                              ((fluent-p before) (fl-pulsed before))
                              (t (error 'type-error
                                        :format-control "partial-order: (:order BEFORE AFTER) with BEFORE ~s, which is neither a task (a with-tags tag) nor a fluent"
                                        :format-arguments (list before))))))

(defmacro partial-order ((&rest steps) &rest orderings)
  "Runs STEPS as parallel tasks, except that for each (:order A B) the task B starts only once
the task A has ended. A and B are task objects, as with-tags binds them to its tags; steps
that are tags, (:tag NAME FORMS...), are tasks (tagged NAME), others (partial-order I). Used
outside with-tags, partial-order binds its own steps' tags."
  (dolist (o orderings)
    (unless (and (consp o) (eq (car o) :order) (= (length o) 3))
      (error "partial-order: expected (:order TAG-A TAG-B), got ~s" o)))
  (if (some #'%tag-form-p steps)
      ;; Not inside with-tags: its own tags are the ones an ordering may name.
      (let ((tags (mapcar #'cadr (remove-if-not #'%tag-form-p steps))))
        (dolist (o orderings)
          (dolist (x (cdr o))
            (when (and (symbolp x) (not (member x tags)))
              (error "partial-order: ~s names a tag no step has" o))))
        `(with-tags (partial-order ,steps ,@orderings)))
      (let ((names (loop for s in steps for i from 0
                         collect (if (%tag-step-p s) `(tagged ,(cadr (caddr s))) `(partial-order ,i))))
            (thunks (mapcar (lambda (s) (if (%tag-step-p s) (cadddr s) `(lambda () ,s))) steps))
            (codes (mapcar (lambda (s) (if (%tag-step-p s) (cadr (nth 4 s)) s)) steps))
            (objects (mapcar (lambda (s) (if (%tag-step-p s) (cadr s) nil)) steps)))
        `(progn
           ,@(mapcar (lambda (o) `(%order ,(cadr o) ,(caddr o))) orderings)
           (%run-children :par ',names (list ,@thunks) ',codes (list ,@objects))))))

(defun task-dead (task)
  "A fluent that is true once TASK has ended: succeeded, failed or evaporated."
  (fl-funcall (lambda (s) (and (member s '(:succeeded :failed :evaporated)) t)) (status task)))

(defun suspend (task &key reason)
  "CRAM's suspend: TASK and its subtree become :suspended at their next suspension point (a
wait, their start, their end) and stay so until (wake-up TASK); their timers run on, and
evaporation still ends them. REASON, a string, enters the trace."
  (%suspend task reason))

(defmacro with-task-suspended ((task &key reason) &body body)
  "Suspends TASK, waits until it is suspended (or has ended), runs BODY, and wakes TASK up
however BODY ends."
  (let ((tk (gensym "task")))
    `(let ((,tk ,task))
       (unwind-protect
            (progn
              (suspend ,tk :reason ,reason)
              (wait-for (fl-funcall (lambda (s) (and (member s '(:suspended :succeeded :failed :evaporated)) t))
                                    (status ,tk)))
              ,@body)
         (wake-up ,tk)))))

(defvar *run-start-hooks* nil
  "Functions called with no arguments before each top-level plan runs, in the order they were
added: hosts reset their world here, the plan layer its designator ids.")

(defun add-run-start-hook (fn)
  (unless (member fn *run-start-hooks*)
    (setq *run-start-hooks* (append *run-start-hooks* (list fn))))
  fn)

(defun %run-top-level (name thunk code)
  (when (current-task) (error "a top-level plan cannot start while another one runs"))
  (dolist (hook *run-start-hooks*) (funcall hook))
  (%top-level name thunk code))

(defmacro top-level (&body body)
  "Runs BODY as the root task of a new run and returns its value (or signals its failure)."
  `(%run-top-level '(top-level anonymous) (lambda () ,@body) '(progn ,@body)))

(defvar *top-level-plans* nil "The top-level plans defined so far, the latest last.")

(defmacro def-top-level-plan (name lambda-list &body body)
  "Defines NAME as a top-level plan: calling it runs BODY as the root task (top-level NAME)."
  `(progn
     (defun ,name ,lambda-list
       (%run-top-level '(top-level ,name) (lambda () ,@body) '(progn ,@body)))
     (setq *top-level-plans* (append (remove ',name *top-level-plans*) (list ',name)))
     ',name))

(defmacro def-plan (name lambda-list &body body)
  "Defines NAME as a plan: each call runs BODY as a task named (plan NAME)."
  `(progn
     (defun ,name ,lambda-list
       (%run-children :seq '((plan ,name)) (list (lambda () ,@body)) '((progn ,@body)) nil))
     ',name))

(defun replace-task-code (path code &key matching)
  "Makes the node at PATH run CODE instead of its own code, in every later run until
clear-code-replacements. CODE is evaluated with no lexical variables but those of MATCHING: a
pattern matched, each time the node runs, against the code it stands in for (a quoted argument
matches its value), whose ?variables CODE sees bound, e.g. the node's designators."
  (let ((variables (%pattern-variables matching)))
    (%replace-task-code
     path code
     (eval (if matching
               `(lambda ()
                  (%record-replaced-goal)
                  (let ((bindings (%match-code ',matching (%task-replaced-code))))
                    (when (eq bindings :no-match)
                      (error "the replacement at ~a expects code matching ~s, not ~s"
                             (%trace-form (current-task-path)) ',matching
                             (%trace-form (%task-replaced-code))))
                    (let ,(mapcar (lambda (v) `(,v (cdr (assoc ',v bindings)))) variables)
                      ,code)))
               `(lambda () (%record-replaced-goal) ,code))))))

;; A goal task (goal G) still stands for G when its code is replaced, so the trace says so.
(defun %record-replaced-goal ()
  (let ((name (first (current-task-path))))
    (when (and (consp name) (eq (first name) 'goal))
      (%record-goal (second name)))))

;; pm-execute with a timeout: the action runs in a child task raced against the timeout's. At
;; the deadline the action's task evaporates (its cleanups run, the module passes to the next
;; task in its queue) and the calling task fails with a process-module-timeout.
(defun %pm-execute-within (module action timeout)
  (let* ((answered nil)
         (result (%run-children :pursue (list (list 'pm-execute module) (list 'timeout timeout))
                                (list (lambda () (prog1 (%pm-execute module action)
                                                   (setq answered t)))
                                      (lambda () (wait-duration timeout)))
                                (list (list 'pm-execute module action)
                                      (list 'wait-duration timeout))
                                nil)))
    (if answered
        result
        (fail 'process-module-timeout :module module :timeout timeout
              :format-control "process module ~a did not answer within ~a s"
              :format-arguments (list module timeout)))))
