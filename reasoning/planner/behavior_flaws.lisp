;;;; Behaviour flaws (the paper's Section VI.B): a flaw class is a Prolog query over an execution
;;;; trace, placed in a hierarchy under behavior-flaw. find-flaws runs the queries of a class and
;;;; of the classes below it and returns one flaw per distinct answer, the most specific classes
;;;; first. The transformation rules and the planning loop build on the flaws it returns.

;;; A class: its parent (nil only for behavior-flaw), its query (nil for a class that only
;;; groups others), where it was defined, and the variables its query uses as tasks (a flaw's
;;; identity, see %flaw-tasks).
(defstruct %flaw-class name parent query source task-variables)

(defvar %*flaw-classes* nil
  "The behaviour flaw classes in the order they were first defined.")

;;; A flaw found in a trace: the class whose query found it, the query's answer (an alist
;;; ((?var . value) ...)), the ids of the tasks it is about, and where its class was defined.
(defstruct flaw class bindings tasks source)

(defun %flaw-class (name)
  (find name %*flaw-classes* :key #'%flaw-class-name))

(defun %flaw-class-names ()
  (mapcar #'%flaw-class-name %*flaw-classes*))

(defun %known-flaw-class (name who)
  (or (%flaw-class name)
      (error "~a: ~s is not a behaviour flaw class (the classes: ~{~a~^ ~})"
             who name (%flaw-class-names))))

(defun behavior-flaw-class-p (name)
  "Whether NAME names a behaviour flaw class."
  (and (%flaw-class name) t))

(defun behavior-flaw-classes ()
  "The names of the behaviour flaw classes, in the order they were defined."
  (%flaw-class-names))

(defun flaw-class-parent (name)
  "The class NAME specializes; nil for behavior-flaw."
  (%flaw-class-parent (%known-flaw-class name 'flaw-class-parent)))

(defun flaw-class-query (name)
  "The Prolog query of the class NAME, or nil when it only groups other classes."
  (%flaw-class-query (%known-flaw-class name 'flaw-class-query)))

(defun flaw-class-source (name)
  "Where the class NAME was defined, \"file:line:col\"."
  (%flaw-class-source (%known-flaw-class name 'flaw-class-source)))

(defun flaw-class-ancestors (name)
  "NAME and the classes above it, NAME first and behavior-flaw last."
  (let ((chain nil))
    (do ((c name (flaw-class-parent c))) ((null c) (nreverse chain))
      (push c chain))))

(defun flaw-subclass-p (name ancestor)
  "Whether the class NAME is ANCESTOR or below it."
  (and (member ancestor (flaw-class-ancestors name)) t))

(defun flaw-classes (flaw)
  "The classes FLAW belongs to, the most specific first."
  (flaw-class-ancestors (flaw-class flaw)))

(defun flaw-is-a (flaw class)
  "Whether FLAW belongs to CLASS."
  (flaw-subclass-p (flaw-class flaw) class))

(defun flaw-binding (flaw variable)
  "The value FLAW's query bound VARIABLE (?name) to, and whether it bound it."
  (let ((binding (assoc variable (flaw-bindings flaw))))
    (values (cdr binding) (and binding t))))

;;; Checking a definition.

(defun %prolog-variable-p (x)
  (and (symbolp x) x (not (keywordp x))
       (let ((name (symbol-name x))) (and (> (length name) 0) (char= (char name 0) #\?)))))

(defun %improper-list-p (x)
  (do ((p x (cdr p))) ((atom p) p)))

;;; Why GOAL is not a query the engine can run, or nil. Subgoals of the control forms are checked
;;; too; whether each predicate exists is only known when the query runs.
(defun %flaw-query-problem (goal)
  (cond ((%prolog-variable-p goal) nil)
        ((or (atom goal) (%improper-list-p goal) (not (symbolp (car goal))) (null (car goal))
             (keywordp (car goal)) (%prolog-variable-p (car goal)))
         (format nil "~s is not a goal (PREDICATE ARGUMENT...)" goal))
        (t (let ((subgoals (case (car goal)
                             ((and or) (cdr goal))
                             ((not thnot once call) (cdr goal))
                             ((-> *-> forall) (cdr goal))
                             ((findall bagof setof) (cddr goal)))))
             (some #'%flaw-query-problem subgoals)))))

;;; Where the trace predicates take a task (argument positions, from 0).
(defparameter %*task-arguments*
  '((task 0) (task-path 0) (task-name 0) (subtask 0 1) (subtask+ 0 1) (task-sibling 0 1)
    (task-goal 0) (goal-object 0) (task-status 0) (task-outcome 0) (task-result 0)
    (task-error 0) (task-created-at 0) (task-started-at 0) (task-ended-at 0) (task-location 0)
    (task-location-designator 0)))

(defun %task-variables (query)
  (let ((found nil))
    (labels ((walk (term)
               (when (and (consp term) (not (%improper-list-p term)))
                 (dolist (i (cdr (assoc (car term) %*task-arguments*)))
                   (let ((arg (nth (1+ i) term)))
                     (when (%prolog-variable-p arg) (pushnew arg found))))
                 (mapc #'walk term))))
      (walk query))
    (nreverse found)))

;;; The error is signalled from the definition's own form, so the runtime puts its file:line:col
;;; in front of the message.
(defun %flaw-definition-error (name control &rest arguments)
  (error "def-behavior-flaw ~a: ~a" name (apply #'format nil control arguments)))

(defun %def-behavior-flaw (name options source)
  (unless (and (symbolp name) name (not (keywordp name)))
    (%flaw-definition-error name "the name must be a symbol, not nil or a keyword"))
  (when (eq name 'behavior-flaw)
    (%flaw-definition-error name "behavior-flaw is the root class and cannot be redefined"))
  (when (%improper-list-p options)
    (%flaw-definition-error name "expected :specializes PARENT :flaw QUERY"))
  (let ((parent nil) (query nil) (seen nil))
    (do ((p options (cddr p))) ((null p))
      (let ((key (car p)))
        (unless (member key '(:specializes :flaw))
          (%flaw-definition-error name "~s is not an option (expected :specializes or :flaw)"
                                  key))
        (when (member key seen)
          (%flaw-definition-error name "~s is given twice" key))
        (push key seen)
        (unless (consp (cdr p))
          (%flaw-definition-error name "~s needs a value" key))
        (if (eq key :specializes) (setq parent (cadr p)) (setq query (cadr p)))))
    (unless (member :specializes seen)
      (%flaw-definition-error name "expected :specializes PARENT (behavior-flaw or below)"))
    (unless (%flaw-class parent)
      (%flaw-definition-error name
                              "the parent ~s is not a behaviour flaw class (the classes: ~{~a~^ ~})"
                              parent (%flaw-class-names)))
    (when (and (%flaw-class name) (flaw-subclass-p parent name))
      (%flaw-definition-error name "specializing ~a, which is below it, makes a cycle" parent))
    (when (member :flaw seen)
      (let ((problem (%flaw-query-problem query)))
        (when (or problem (null query))
          (%flaw-definition-error name "a malformed :flaw query: ~a"
                                  (or problem "nil is not a goal (PREDICATE ARGUMENT...)")))))
    (%define-flaw-class name parent query source)
    name))

(defun %define-flaw-class (name parent query source)
  (let ((class (make-%flaw-class :name name :parent parent :query query :source source
                                 :task-variables (%task-variables query)))
        (old (%flaw-class name)))
    (if old
        (setq %*flaw-classes* (substitute class old %*flaw-classes*))
        (setq %*flaw-classes* (append %*flaw-classes* (list class))))))

(defmacro def-behavior-flaw (&whole form name &rest options)
  "(def-behavior-flaw NAME :specializes PARENT [:flaw QUERY]): the behaviour flaw class NAME
below PARENT. QUERY is a Prolog query over the execution trace; each of its answers is a flaw.
A class without :flaw only groups the classes below it. Evaluated again, it redefines NAME."
  `(%def-behavior-flaw ',name ',options ,(%form-source form)))

;;; Finding flaws.

(defun %flaw-depth (class)
  (length (flaw-class-ancestors (%flaw-class-name class))))

;;; The tasks the answer is about: the values of the query's task variables, in id order, so
;;; that the answer pairing task 1 with task 2 and the one pairing task 2 with task 1 are one
;;; flaw. A query with no task variable is identified by its whole answer.
(defun %flaw-tasks (class bindings)
  (let ((ids nil))
    (dolist (v (%flaw-class-task-variables class))
      (let ((binding (assoc v bindings)))
        (when binding (pushnew (cdr binding) ids :test #'equal))))
    (if (every #'integerp ids) (sort ids #'<) (nreverse ids))))

(defun %flaw-answers (class)
  (handler-case (force-ll (prolog (%flaw-class-query class)))
    (error (e)
      (error "~a: the query of the behaviour flaw ~a failed: ~a"
             (or (%flaw-class-source class) "(unknown place)") (%flaw-class-name class) e))))

(defun %find-flaws (root)
  (let ((classes (stable-sort (remove-if-not (lambda (c)
                                               (and (%flaw-class-query c)
                                                    (flaw-subclass-p (%flaw-class-name c) root)))
                                             (copy-list %*flaw-classes*))
                              #'> :key #'%flaw-depth))
        (flaws nil))
    (dolist (class classes (nreverse flaws))
      (let ((seen nil))
        (dolist (bindings (%flaw-answers class))
          (let* ((tasks (%flaw-tasks class bindings))
                 (identity (or tasks bindings)))
            (unless (member identity seen :test #'equal)
              (push identity seen)
              (push (make-flaw :class (%flaw-class-name class) :bindings bindings :tasks tasks
                               :source (%flaw-class-source class))
                    flaws))))))))

(defun find-flaws (&optional trace class)
  "(find-flaws [TRACE] [CLASS]): the flaws of CLASS (default behavior-flaw) and the classes below
it in TRACE: a trace file's name, :live for the last run's, or nil (or left out) for the trace
the trace predicates answer over. The most specific classes come first, each class's flaws in
the order its query found them; answers about the same tasks are one flaw."
  (when (and trace (symbolp trace) (not (keywordp trace)))
    (setq class trace trace nil))
  (unless (or (null trace) (stringp trace) (eq trace :live))
    (error "find-flaws: ~s is not a trace file name (a string), :live, or a flaw class" trace))
  (let ((root (or class 'behavior-flaw)))
    (%known-flaw-class root 'find-flaws)
    (if trace
        (call-with-trace trace (lambda () (%find-flaws root)))
        (%find-flaws root))))

(defun print-flaws (flaws &optional (stream *standard-output*))
  "Prints FLAWS as rpl's :flaws and `rpl flaws` show them: per flaw its classes, its tasks and
its bindings."
  (if (null flaws)
      (format stream "no behaviour flaws~%")
      (dolist (f flaws)
        (format stream "~{~a~^ < ~}~%" (flaw-classes f))
        (when (flaw-tasks f) (format stream "  tasks: ~{~a~^ ~}~%" (flaw-tasks f)))
        (dolist (b (flaw-bindings f))
          (format stream "  ~a = ~s~%" (car b) (cdr b)))))
  (length flaws))
