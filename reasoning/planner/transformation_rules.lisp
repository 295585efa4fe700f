;;;; Transformation rules (the paper's Section VI.B.3): a rule fixes the flaws of a class. Its
;;;; input schema is matched against the code tree at the task paths the flaw bound, its
;;;; transformation computes new values from the flaw's bindings and the match, and its output
;;;; says what code each matched task runs instead. Applying a rule gives code-tree
;;;; replacements (replace-task-code), which the planning loop projects and a plan file keeps.

;;; A rule: the flaw class it fixes, an optional Prolog query that binds more of the trace,
;;; ((?task SCHEMA) ...), ((?var FORM) ...), ((?task CODE) ...), and where it was defined.
(defstruct %transformation-rule name fixes where input transformation output source)

(defvar %*transformation-rules* nil
  "The transformation rules in the order they were first defined.")

(defun %transformation-rule (name)
  (find name %*transformation-rules* :key #'%transformation-rule-name))

(defun transformation-rules ()
  "The names of the transformation rules, in the order they were defined."
  (mapcar #'%transformation-rule-name %*transformation-rules*))

(defun %known-rule (name who)
  (or (%transformation-rule name)
      (error "~a: ~s is not a transformation rule (the rules: ~{~a~^ ~})"
             who name (transformation-rules))))

(defun transformation-rule-fixes (name)
  "The flaw class the rule NAME fixes."
  (%transformation-rule-fixes (%known-rule name 'transformation-rule-fixes)))

(defun transformation-rule-source (name)
  "Where the rule NAME was defined, \"file:line:col\"."
  (%transformation-rule-source (%known-rule name 'transformation-rule-source)))

(defun rules-fixing (flaw)
  "The names of the rules whose :fixes class FLAW belongs to, in definition order."
  (mapcar #'%transformation-rule-name
          (remove-if-not (lambda (r) (flaw-is-a flaw (%transformation-rule-fixes r)))
                         %*transformation-rules*)))

;;; Checking a definition. Errors are signalled from the definition's own form, so they carry
;;; its file:line:col.

(defun %rule-definition-error (name control &rest arguments)
  (error "def-transformation-rule ~a: ~a" name (apply #'format nil control arguments)))

(defun %check-pairs (name option pairs what)
  (unless (and (consp pairs) (not (%improper-list-p pairs)))
    (%rule-definition-error name "~s needs a list of ~a, not ~s" option what pairs))
  (dolist (pair pairs)
    (unless (and (consp pair) (%prolog-variable-p (car pair)) (consp (cdr pair))
                 (null (cddr pair)))
      (%rule-definition-error name "~s: ~s is not ~a" option pair what))))

(defun %def-transformation-rule (name options source)
  (unless (and (symbolp name) name (not (keywordp name)))
    (%rule-definition-error name "the name must be a symbol, not nil or a keyword"))
  (when (%improper-list-p options)
    (%rule-definition-error name "expected :fixes FLAW :input SCHEMA :output PLAN"))
  (let ((values nil) (seen nil))
    (do ((p options (cddr p))) ((null p))
      (let ((key (car p)))
        (unless (member key '(:fixes :where :input :transformation :output))
          (%rule-definition-error
           name "~s is not an option (expected :fixes, :where, :input, :transformation or :output)"
           key))
        (when (member key seen) (%rule-definition-error name "~s is given twice" key))
        (push key seen)
        (unless (consp (cdr p)) (%rule-definition-error name "~s needs a value" key))
        (setf (getf values key) (cadr p))))
    (dolist (key '(:fixes :input :output))
      (unless (member key seen)
        (%rule-definition-error name "expected ~s (see def-transformation-rule's documentation)"
                                key)))
    (let ((fixes (getf values :fixes))
          (where (getf values :where))
          (input (getf values :input))
          (transformation (getf values :transformation))
          (output (getf values :output)))
      (unless (%flaw-class fixes)
        (%rule-definition-error name "~s is not a behaviour flaw class (the classes: ~{~a~^ ~})"
                                fixes (%flaw-class-names)))
      (when (member :where seen)
        (let ((problem (or (%flaw-query-problem where)
                           (and (null where) "nil is not a goal (PREDICATE ARGUMENT...)"))))
          (when problem (%rule-definition-error name "a malformed :where query: ~a" problem))))
      (%check-pairs name :input input "(?TASK SCHEMA): a task variable and a code pattern")
      (when (member :transformation seen)
        (unless (listp transformation)
          (%rule-definition-error name ":transformation needs a list of (?VARIABLE FORM), not ~s"
                                  transformation))
        (when transformation
          (%check-pairs name :transformation transformation "(?VARIABLE FORM)")))
      (%check-pairs name :output output "(?TASK CODE): a task of :input and its new code")
      (do ((rest output (cdr rest))) ((null rest))
        (when (assoc (caar rest) (cdr rest))
          (%rule-definition-error name ":output gives ~a new code twice" (caar rest))))
      (dolist (pair output)
        (unless (assoc (car pair) input)
          (%rule-definition-error name ":output names ~a, which is not a task of :input (~{~a~^ ~})"
                                  (car pair) (mapcar #'car input))))
      (let ((rule (make-%transformation-rule :name name :fixes fixes :where where :input input
                                             :transformation transformation :output output
                                             :source source))
            (old (%transformation-rule name)))
        (if old
            (setq %*transformation-rules* (substitute rule old %*transformation-rules*))
            (setq %*transformation-rules* (append %*transformation-rules* (list rule))))
        name))))

(defmacro def-transformation-rule (&whole form name &rest options)
  "(def-transformation-rule NAME :fixes FLAW [:where QUERY] :input ((?TASK SCHEMA) ...)
[:transformation ((?VAR FORM) ...)] :output ((?TASK CODE) ...)): a rule that fixes flaws of
the class FLAW (or below it). QUERY, a Prolog query over the flaw's trace, binds more of it.
Each SCHEMA is matched against the code of the task ?TASK's node; each FORM computes ?VAR from
the flaw's bindings, QUERY's and the match's; each CODE is what ?TASK's node runs instead: the
schema's ?variables stay variables, bound from the node's code in every later run, and the
other ?variables become the values the flaw and the transformation gave them."
  `(%def-transformation-rule ',name ',options ,(%form-source form)))

;;; Applying a rule to a flaw, on the trace and code tree of the run the flaw was found in.

;; The result of an application: :applied with its replacements, each (:path PATH :code CODE
;; :matching SCHEMA :task ID), or :not-applicable or :failed with the reason.
(defun %rule-outcome (status &rest plist) (list* :status status plist))

(defun %first-answer (query)
  (let ((answers (prolog query)))
    (and answers (car answers))))

(defun %substitute-bindings (form bindings)
  (cond ((%prolog-variable-p form)
         (let ((b (assoc form bindings))) (if b (cdr b) form)))
        ((consp form) (cons (%substitute-bindings (car form) bindings)
                            (%substitute-bindings (cdr form) bindings)))
        (t form)))

;; Whether X is data a plan file can hold: it prints and reads back as itself.
(defun %readable-data-p (x)
  (cond ((consp x) (and (%readable-data-p (car x)) (%readable-data-p (cdr x))))
        (t (or (null x) (symbolp x) (numberp x) (stringp x) (characterp x)))))

(defun %code-literal (value)
  (if (or (numberp value) (stringp value) (keywordp value) (eq value t) (null value))
      value
      (list 'quote value)))

;; CODE with every ?variable of CONSTANTS replaced by its value: where the code is evaluated,
;; a literal of it; where it is data (DEPTH backquotes deep, or QUOTED), the value itself. So
;; ,?var of a self-evaluating value is the value, and ?var in '(...) or outside `(...)'s commas
;; is the value, not (quote value).
(defun %instantiate-output (code constants &optional (depth 0) quoted)
  (let ((data (or quoted (> depth 0))))
    (cond ((and (consp code) (member (car code) '(unquote unquote-splicing)) (consp (cdr code))
                (null (cddr code)) (> depth 0))
           (let ((inner (%instantiate-output (cadr code) constants (- depth 1) nil)))
             (if (and (eq (car code) 'unquote) (= depth 1) (%prolog-variable-p (cadr code))
                      (assoc (cadr code) constants)
                      (not (and (consp inner) (eq (car inner) 'quote))))
                 inner
                 (list (car code) inner))))
          ((and (consp code) (eq (car code) 'quasiquote) (consp (cdr code)) (null (cddr code)))
           (list 'quasiquote (%instantiate-output (cadr code) constants (+ depth 1) quoted)))
          ((and (consp code) (eq (car code) 'quote) (consp (cdr code)) (null (cddr code)) (not data))
           (list 'quote (%instantiate-output (cadr code) constants depth t)))
          ((%prolog-variable-p code)
           (let ((b (assoc code constants)))
             (cond ((null b) code)
                   (data (cdr b))
                   (t (%code-literal (cdr b))))))
          ((consp code) (cons (%instantiate-output (car code) constants depth quoted)
                              (%instantiate-output (cdr code) constants depth quoted)))
          (t code))))

(defun %variables-in (form)
  (cond ((%prolog-variable-p form) (list form))
        ((consp form) (union (%variables-in (car form)) (%variables-in (cdr form))))
        (t nil)))

(defun %run-transformation (transformation bindings)
  (let ((form `(let* (,@(mapcar (lambda (b) `(,(car b) ',(cdr b))) bindings)
                      ,@transformation)
                 (list ,@(mapcar (lambda (pair) `(cons ',(car pair) ,(car pair)))
                                 transformation)))))
    (eval form)))

(defun %replaced-path-p (path)
  (let ((text (prin1-to-string path)))
    (and (find text (%code-replacements) :key #'first :test #'string=) t)))

(defun apply-transformation-rule (name flaw)
  "Applies the rule NAME to FLAW, on the trace the trace predicates answer over and the code tree
of the run it describes (the live one after a projection). Returns a plist: :status :applied
with :replacements ((:path PATH :code CODE :matching SCHEMA :task ID) ...), or :status
:not-applicable or :failed with :reason. It installs nothing."
  (let* ((rule (%known-rule name 'apply-transformation-rule))
         (bindings (copy-list (flaw-bindings flaw))))
    (block apply
      (unless (flaw-is-a flaw (%transformation-rule-fixes rule))
        (return-from apply
          (%rule-outcome :not-applicable
                         :reason (format nil "it fixes ~a, and the flaw is a ~a"
                                         (%transformation-rule-fixes rule) (flaw-class flaw)))))
      (when (%transformation-rule-where rule)
        (let ((answer (handler-case
                          (%first-answer (%substitute-bindings (%transformation-rule-where rule)
                                                               bindings))
                        (error (e)
                          (return-from apply
                            (%rule-outcome :failed
                                           :reason (format nil "~a: its :where query failed: ~a"
                                                           (%transformation-rule-source rule) e)))))))
          (unless answer
            (return-from apply
              (%rule-outcome :not-applicable :reason "its :where query has no answer")))
          (setq bindings (append bindings answer))))
      (let ((matched nil) (tasks nil))
        (dolist (pair (%transformation-rule-input rule))
          (destructuring-bind (variable schema) pair
            (let* ((id (cdr (assoc variable bindings)))
                   (path (and (integerp id)
                              (cdr (assoc '?path (%first-answer `(task-path ,id ?path))))))
                   (code (and path (task-code path))))
              (unless (integerp id)
                (return-from apply
                  (%rule-outcome :not-applicable
                                 :reason (if (assoc variable bindings)
                                             (format nil "~a is ~s, not a task" variable id)
                                             (format nil "the flaw does not bind ~a" variable)))))
              (unless path
                (return-from apply
                  (%rule-outcome :not-applicable
                                 :reason (format nil "task ~a is not in the trace" id))))
              (let ((match (%match-code schema code matched)))
                (when (eq match :no-match)
                  (return-from apply
                    (%rule-outcome :not-applicable
                                   :reason (if (%replaced-path-p path)
                                               (format nil "task ~a runs a replacement already, which does not match ~s"
                                                       id schema)
                                               (format nil "the code of task ~a, ~s, does not match ~s"
                                                       id (%trace-form code) schema)))))
                ;; A node runs one replacement, matched against the node's own code: a second
                ;; would discard the first and bind its schema from code it was not matched on.
                (when (%replaced-path-p path)
                  (return-from apply
                    (%rule-outcome :not-applicable
                                   :reason (format nil "task ~a runs a replacement already, which this rule's would discard: a rule rewrites a node's own code, not an earlier rule's"
                                                   id))))
                (setq matched match)
                (push (list variable id path schema) tasks)))))
        (setq tasks (nreverse tasks))
        ;; The match's values (this run's designators) shadow the trace's for the transformation.
        (let* ((visible (append matched bindings))
               (computed (handler-case (%run-transformation
                                        (%transformation-rule-transformation rule) visible)
                           (error (e)
                             (return-from apply
                               (%rule-outcome :failed
                                              :reason (format nil "~a: its transformation failed: ~a"
                                                              (%transformation-rule-source rule)
                                                              e))))))
               (runtime-variables (mapcar #'car matched))
               (constants (append computed
                                  (remove-if (lambda (b) (member (car b) runtime-variables))
                                             bindings)))
               (replacements nil))
          (dolist (pair (%transformation-rule-output rule))
            (destructuring-bind (variable code) pair
              (let ((task (assoc variable tasks)))
                (dolist (v (%variables-in code))
                  (let ((b (assoc v constants)))
                    (when (and b (not (%readable-data-p (cdr b))))
                      (return-from apply
                        (%rule-outcome
                         :failed
                         :reason (format nil "~a: ~a in :output holds ~s, which a plan file cannot hold; refer to the run's objects through the :input schema's variables"
                                         (%transformation-rule-source rule) v (cdr b)))))))
                (push (list :path (third task) :code (%instantiate-output code constants)
                            :matching (fourth task) :task (second task))
                      replacements))))
          (%rule-outcome :applied :replacements (nreverse replacements)))))))

(defun install-replacements (replacements)
  "Installs REPLACEMENTS, as apply-transformation-rule returns them, with replace-task-code."
  (dolist (r replacements)
    (replace-task-code (getf r :path) (getf r :code) :matching (getf r :matching))))
