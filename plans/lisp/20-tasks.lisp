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

;; (:tag NAME FORMS...) runs FORMS as a task named (tagged NAME).
(defun %tagged-task (name forms)
  `(%run-children :seq '((tagged ,name)) (list (lambda () ,@forms)) '((progn ,@forms)) nil))

(defun %expand-tags (form)
  (cond ((atom form) form)
        ((eq (car form) 'quote) form)
        ((and (eq (car form) :tag) (consp (cdr form)) (symbolp (cadr form)))
         (%tagged-task (cadr form) (mapcar #'%expand-tags (cddr form))))
        (t (let ((out nil) (p form))
             (loop while (consp p) do (push (%expand-tags (car p)) out) (setq p (cdr p)))
             (let ((l (nreverse out))) (if p (append l p) l))))))

(defmacro with-tags (&body body)
  "Runs BODY; each (:tag NAME FORMS...) in it runs FORMS as a task named (tagged NAME)."
  `(progn ,@(mapcar #'%expand-tags body)))

(defmacro partial-order ((&rest steps) &rest orderings)
  "Runs STEPS as parallel tasks, except that for each (:order A B) the step tagged B starts
only once the step tagged A has ended. Steps are tagged with (:tag NAME FORMS...)."
  (let* ((tags (loop for s in steps for i from 0
                     when (and (consp s) (eq (car s) :tag)) collect (cons (cadr s) i)))
         (names (loop for s in steps for i from 0
                      collect (if (and (consp s) (eq (car s) :tag))
                                  (list 'tagged (cadr s))
                                  (list 'partial-order i))))
         (bodies (loop for s in steps
                       collect (if (and (consp s) (eq (car s) :tag)) (cddr s) (list s))))
         (orders (mapcar (lambda (o)
                           (unless (and (consp o) (eq (car o) :order) (= (length o) 3))
                             (error "partial-order: expected (:order TAG-A TAG-B), got ~s" o))
                           (let ((a (assoc (cadr o) tags)) (b (assoc (caddr o) tags)))
                             (unless (and a b)
                               (error "partial-order: ~s names a tag no step has" o))
                             (cons (cdr a) (cdr b))))
                         orderings)))
    `(%run-children :par ',names
                    (list ,@(mapcar (lambda (b) `(lambda () ,@(mapcar #'%expand-tags b))) bodies))
                    ',(mapcar (lambda (b) `(progn ,@b)) bodies)
                    ',orders)))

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

(defun replace-task-code (path code)
  "Makes the node at PATH run CODE (a form, evaluated with no lexical variables) instead of its
own code, in every later run until clear-code-replacements."
  (%replace-task-code path code (eval `(lambda () ,code))))
