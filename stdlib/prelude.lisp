;;;; The prelude: the Common Lisp macros every plan file relies on, written in the dialect
;;;; itself over the evaluator's special forms (%while, block, let, ...). Loaded into every
;;;; interpreter before user code.

(defmacro defun (name lambda-list &body body)
  (if (consp body) (if (stringp (car body)) (if (consp (cdr body)) (setq body (cdr body)))))
  `(%defun ',name (%named-lambda ,name ,lambda-list (block ,name ,@body))))

(defmacro when (test &body body) `(if ,test (progn ,@body) nil))
(defmacro unless (test &body body) `(if ,test nil (progn ,@body)))

(defmacro cond (&rest clauses)
  (if (null clauses)
      nil
      (let ((clause (car clauses)))
        (if (null (cdr clause))
            (let ((g (gensym "c")))
              `(let ((,g ,(car clause))) (if ,g ,g (cond ,@(cdr clauses)))))
            `(if ,(car clause) (progn ,@(cdr clause)) (cond ,@(cdr clauses)))))))

(defmacro and (&rest forms)
  (cond ((null forms) t)
        ((null (cdr forms)) (car forms))
        (t `(if ,(car forms) (and ,@(cdr forms)) nil))))

(defmacro or (&rest forms)
  (cond ((null forms) nil)
        ((null (cdr forms)) (car forms))
        (t (let ((g (gensym "or")))
             `(let ((,g ,(car forms))) (if ,g ,g (or ,@(cdr forms))))))))

(defmacro defvar (name &optional (value nil value-p) doc)
  (%proclaim-special name)
  (if value-p
      `(progn (if (%defvar-assigns-p ',name) (%defparameter ',name ,value)) ',name)
      `(progn (%proclaim-special ',name) ',name)))

(defmacro defparameter (name value &optional doc)
  (%proclaim-special name)
  `(progn (%defparameter ',name ,value) ',name))

(defmacro defconstant (name value &optional doc)
  `(progn (%defconstant ',name ,value) ',name))

(defmacro declaim (&rest specs) nil)
(defmacro in-package (name) nil)

(defmacro return (&optional value) `(return-from nil ,value))
(defmacro prog1 (first &body body)
  (let ((g (gensym "p")))
    `(let ((,g ,first)) ,@body ,g)))
(defmacro prog2 (first second &body body) `(progn ,first (prog1 ,second ,@body)))

(defmacro flet (bindings &body body)
  `(let ,(mapcar (lambda (b) `(,(car b) (%named-lambda ,(car b) ,(cadr b) (block ,(car b) ,@(cddr b)))))
                 bindings)
     ,@body))

(defmacro labels (bindings &body body)
  `(let ,(mapcar (lambda (b) (list (car b) nil)) bindings)
     ,@(mapcar (lambda (b)
                 `(setq ,(car b) (%named-lambda ,(car b) ,(cadr b) (block ,(car b) ,@(cddr b)))))
               bindings)
     ,@body))

(defmacro macrolet (bindings &body body)
  (error "macrolet is not supported; use defmacro at top level"))

;;; Places. A setf expander is a function of (argument-forms value-form) returning the form
;;; that stores; it is kept on the accessor's plist.
(defun %setf-expander (accessor) (get accessor '%setf-expander))
(defmacro define-setf-expander* (accessor lambda-list value &body body)
  `(progn (%put ',accessor '%setf-expander
                (lambda (%args ,value) (destructuring-bind ,lambda-list %args ,@body)))
          ',accessor))
(defmacro defsetf (accessor updater)
  ;; Short form: (setf (accessor args...) v) becomes (updater args... v), which returns v.
  `(define-setf-expander* ,accessor (&rest args) v (append (list ',updater) args (list v))))

(defmacro define-symbol-macro (name expansion)
  "Makes NAME, where no lexical variable of that name is in scope, stand for EXPANSION: reading
it evaluates EXPANSION, and setq or setf of it sets EXPANSION as a place."
  (unless (and (symbolp name) name (not (keywordp name)) (not (eq name t)))
    (error "define-symbol-macro: ~s is not a symbol that can name a variable" name))
  `(progn (%put ',name '%symbol-macro (list ',expansion)) ',name))

(defun %expand-setf (place value)
  (cond ((symbolp place) `(setq ,place ,value))
        ((and (consp place) (%setf-expander (car place)))
         (funcall (%setf-expander (car place)) (cdr place) value))
        ((and (consp place) (macro-function (car place)))
         (%expand-setf (macroexpand-1 place) value))
        (t (error "setf: ~s is not a place this Lisp knows how to set" place))))

(defmacro setf (&rest pairs)
  (cond ((null pairs) nil)
        ((null (cddr pairs)) (%expand-setf (car pairs) (cadr pairs)))
        (t `(progn ,@(let ((forms nil))
                       (%while pairs
                         (setq forms (cons (%expand-setf (car pairs) (cadr pairs)) forms))
                         (setq pairs (cddr pairs)))
                       (reverse forms))))))

(defmacro psetq (&rest pairs)
  (let ((temps nil) (sets nil))
    (%while pairs
      (let ((g (gensym "ps")))
        (setq temps (cons (list g (cadr pairs)) temps))
        (setq sets (cons `(setq ,(car pairs) ,g) sets)))
      (setq pairs (cddr pairs)))
    `(let ,(reverse temps) ,@(reverse sets) nil)))

(define-setf-expander* car (x) v (let ((g (gensym "v"))) `(let ((,g ,v)) (rplaca ,x ,g) ,g)))
(define-setf-expander* cdr (x) v (let ((g (gensym "v"))) `(let ((,g ,v)) (rplacd ,x ,g) ,g)))
(define-setf-expander* first (x) v `(setf (car ,x) ,v))
(define-setf-expander* rest (x) v `(setf (cdr ,x) ,v))
(define-setf-expander* second (x) v `(setf (car (cdr ,x)) ,v))
(define-setf-expander* third (x) v `(setf (car (cddr ,x)) ,v))
(define-setf-expander* cadr (x) v `(setf (car (cdr ,x)) ,v))
(define-setf-expander* cddr (x) v `(setf (cdr (cdr ,x)) ,v))
(define-setf-expander* caar (x) v `(setf (car (car ,x)) ,v))
(define-setf-expander* nth (n x) v `(setf (car (nthcdr ,n ,x)) ,v))
(define-setf-expander* symbol-value (s) v `(set ,s ,v))
(define-setf-expander* gethash (key table &optional default) v `(%puthash ,key ,table ,v))
(define-setf-expander* get (sym indicator &optional default) v `(%put ,sym ,indicator ,v))
(define-setf-expander* aref (array &rest indices) v `(%aset ,array ,@indices ,v))
(define-setf-expander* svref (array index) v `(%aset ,array ,index ,v))
(define-setf-expander* elt (seq index) v `(%setelt ,seq ,index ,v))
(define-setf-expander* char (s index) v `(%aset ,s ,index ,v))
(define-setf-expander* schar (s index) v `(%aset ,s ,index ,v))
(define-setf-expander* getf (place indicator &optional default) v
  (let ((g (gensym "v")))
    `(let ((,g ,v)) (setf ,place (%putf ,place ,indicator ,g)) ,g)))

;; Place subforms are evaluated once: (incf (aref v (incf i))) bumps i once.
(defun %simplify-place (place)
  (cond ((atom place) (cons nil place))
        ((and (not (%setf-expander (car place))) (macro-function (car place)))
         (%simplify-place (macroexpand-1 place)))
        (t (let ((bindings nil) (args nil) (rest (cdr place)))
             (%while rest
               (let ((a (car rest)))
                 (if (or (atom a) (eq (car a) 'quote))
                     (setq args (cons a args))
                     (let ((g (gensym "place")))
                       (setq bindings (cons (list g a) bindings))
                       (setq args (cons g args)))))
               (setq rest (cdr rest)))
             (cons (reverse bindings) (cons (car place) (reverse args)))))))

(defmacro incf (place &optional (delta 1))
  (let ((p (%simplify-place place)))
    `(let* ,(car p) (setf ,(cdr p) (+ ,(cdr p) ,delta)))))
(defmacro decf (place &optional (delta 1))
  (let ((p (%simplify-place place)))
    `(let* ,(car p) (setf ,(cdr p) (- ,(cdr p) ,delta)))))
(defmacro push (item place)
  (let ((p (%simplify-place place)) (g (gensym "item")))
    `(let* ((,g ,item) ,@(car p)) (setf ,(cdr p) (cons ,g ,(cdr p))))))
(defmacro pushnew (item place &rest keys)
  (let ((p (%simplify-place place)) (g (gensym "item")))
    `(let* ((,g ,item) ,@(car p)) (setf ,(cdr p) (adjoin ,g ,(cdr p) ,@keys)))))
(defmacro pop (place)
  (let ((p (%simplify-place place)) (g (gensym "l")))
    `(let* (,@(car p) (,g ,(cdr p))) (prog1 (car ,g) (setf ,(cdr p) (cdr ,g))))))

;;; Conditionals on values.
(defmacro case (key &rest clauses)
  (let ((g (gensym "k")))
    `(let ((,g ,key))
       (cond ,@(mapcar (lambda (c)
                         (let ((keys (car c)))
                           (cond ((or (eq keys t) (eq keys 'otherwise)) `(t ,@(cdr c)))
                                 ((listp keys) `((member ,g ',keys) ,@(cdr c)))
                                 (t `((eql ,g ',keys) ,@(cdr c))))))
                       clauses)))))

(defmacro ecase (key &rest clauses)
  (let ((g (gensym "k")))
    `(let ((,g ,key))
       (case ,g ,@clauses
         (otherwise (error "ecase: ~s fell through; expected one of ~s" ,g
                           ',(apply #'append (mapcar (lambda (c) (if (listp (car c)) (car c) (list (car c)))) clauses))))))))

(defmacro typecase (key &rest clauses)
  (let ((g (gensym "k")))
    `(let ((,g ,key))
       (cond ,@(mapcar (lambda (c)
                         (if (or (eq (car c) t) (eq (car c) 'otherwise))
                             `(t ,@(cdr c))
                             `((typep ,g ',(car c)) ,@(cdr c))))
                       clauses)))))

(defmacro etypecase (key &rest clauses)
  (let ((g (gensym "k")))
    `(let ((,g ,key))
       (typecase ,g ,@clauses
         (otherwise (error 'type-error :format-control "etypecase: ~s fell through; expected one of ~s"
                                       :format-arguments (list ,g ',(mapcar #'car clauses))))))))

(defmacro throw (tag form) `(%throw ,tag (multiple-value-list ,form)))

;;; Iteration.
(defmacro dolist (spec &body body)
  (let ((tail (gensym "tail")))
    (destructuring-bind (var list &optional result) spec
      `(block nil
         (let ((,tail ,list))
           (%while ,tail
             (let ((,var (car ,tail))) ,@body)
             (setq ,tail (cdr ,tail)))
           ,(if result `(let ((,var nil)) ,result) nil))))))

(defmacro dotimes (spec &body body)
  (let ((limit (gensym "limit")))
    (destructuring-bind (var count &optional result) spec
      `(block nil
         (let ((,limit ,count) (,var 0))
           (%while (< ,var ,limit)
             ,@body
             (setq ,var (1+ ,var)))
           ,result)))))

(defun %do-expansion (specs end body sequential)
  (let ((bindings (mapcar (lambda (s) (if (consp s) (list (car s) (cadr s)) (list s nil))) specs))
        (steps (apply #'append
                      (mapcar (lambda (s) (if (and (consp s) (cddr s)) (list (car s) (caddr s)) nil))
                              specs))))
    `(block nil
       (,(if sequential 'let* 'let) ,bindings
        (%while (not ,(car end))
          ,@body
          (,(if sequential 'setq 'psetq) ,@steps))
        ,@(cdr end)))))

(defmacro do (specs end &body body) (%do-expansion specs end body nil))
(defmacro do* (specs end &body body) (%do-expansion specs end body t))

;;; Errors.
(defmacro ignore-errors (&body body)
  (let ((c (gensym "c")))
    `(handler-case (progn ,@body) (error (,c) (values nil ,c)))))

(defmacro assert (test &optional places message &rest args)
  `(unless ,test
     ,(if message
          `(error ,message ,@args)
          `(error "assertion failed: ~s" ',test))))

(defmacro check-type (place type &optional description)
  `(unless (typep ,place ',type)
     (error 'type-error :format-control "type error: ~s is ~s, not of type ~s"
            :format-arguments (list ',place ,place ',type))))

;; (define-condition name (parents) ((slot :initarg :k :reader r :initform f) ...) (:report fn))
(defmacro define-condition (name parents slots &rest options)
  (let ((report (cadr (assoc :report options))))
    `(progn
       (%define-condition-type ',name ',parents)
       ,@(apply #'append
                (mapcar (lambda (slot)
                          (let* ((spec (if (consp slot) slot (list slot)))
                                 (initarg (or (getf (cdr spec) :initarg)
                                              (intern (concatenate 'string ":" (symbol-name (car spec))))))
                                 (reader (or (getf (cdr spec) :reader) (getf (cdr spec) :accessor))))
                            (if reader
                                (list `(defun ,reader (c) (condition-slot c ,initarg)))
                                nil)))
                        slots))
       (%put ',name '%condition-initforms
             (list ,@(apply #'append
                            (mapcar (lambda (slot)
                                      (let ((spec (if (consp slot) slot (list slot))))
                                        (if (member :initform (cdr spec))
                                            (list `(cons ,(or (getf (cdr spec) :initarg)
                                                              (intern (concatenate 'string ":" (symbol-name (car spec)))))
                                                         (lambda () ,(getf (cdr spec) :initform))))
                                            nil)))
                                    slots))))
       ,@(if report
             (list `(%put ',name '%condition-report
                          ,(if (stringp report)
                               `(lambda (c) ,report)
                               `(lambda (c) (with-output-to-string (s) (funcall ,report c s)))))))
       ',name)))

;;; Multiple values.
(defmacro nth-value (n form) `(nth ,n (multiple-value-list ,form)))
(defmacro multiple-value-setq (vars form)
  (let ((temps (mapcar (lambda (v) (gensym "mv")) vars)))
    `(multiple-value-bind ,temps ,form
       ,@(mapcar (lambda (v g) `(setq ,v ,g)) vars temps)
       ,(car temps))))
(defmacro multiple-value-prog1 (first &body body)
  (let ((g (gensym "vals")))
    `(let ((,g (multiple-value-list ,first))) ,@body (values-list ,g))))

;;; Output.
(defmacro with-output-to-string (spec &body body)
  (let ((var (car spec)))
    `(let ((,var (make-string-output-stream)))
       (let ((*standard-output* ,var)) ,@body)
       (get-output-stream-string ,var))))

(defmacro with-input-from-string (spec &body body)
  `(let ((,(car spec) (make-string-input-stream ,(cadr spec)))) ,@body))

;;; Structures: (defstruct name slot (slot default) ...) gives make-NAME with keyword
;;; arguments, NAME-p, copy-NAME and a setf-able NAME-SLOT accessor per slot.
(defmacro defstruct (name-and-options &rest slots)
  (let* ((name (if (consp name-and-options) (car name-and-options) name-and-options))
         (sname (symbol-name name))
         (slots (if (stringp (car slots)) (cdr slots) slots))
         (specs (mapcar (lambda (s) (if (consp s) s (list s nil))) slots))
         (index 0))
    `(progn
       (%put ',name '%struct-slots ',(mapcar #'car specs))
       (defun ,(intern (concatenate 'string "make-" sname))
           (&key ,@(mapcar (lambda (s) (list (car s) (cadr s))) specs))
         (%make-struct ',name ,@(mapcar #'car specs)))
       (defun ,(intern (concatenate 'string sname "-p")) (x) (%struct-typep x ',name))
       (defun ,(intern (concatenate 'string "copy-" sname)) (x) (%copy-struct x ',name))
       ,@(apply #'append
                (mapcar (lambda (s)
                          (let ((accessor (intern (concatenate 'string sname "-" (symbol-name (car s)))))
                                (i (+ 1 index)))
                            (setq index (1+ index))
                            (list `(defun ,accessor (x) (%struct-ref x ',name ,i))
                                  `(define-setf-expander* ,accessor (x) v
                                     (list '%struct-set x '',name ,i v)))))
                        specs))
       ',name)))

;;; loop: the common clauses: for/as (in on across from to below downto by = then), repeat,
;;; with, while, until, when/if/unless, do, collect/append/nconc/sum/count/maximize/minimize
;;; (with into), return, always/never/thereis, initially/finally.
(defun %loop-pattern-vars (pattern)
  (cond ((null pattern) nil)
        ((symbolp pattern) (list pattern))
        (t (append (%loop-pattern-vars (car pattern)) (%loop-pattern-vars (cdr pattern))))))

;; Assignments that destructure `form` into `pattern`, as in (loop for (a . b) in ...).
(defun %loop-pattern-setqs (pattern form)
  (cond ((null pattern) nil)
        ((symbolp pattern) (list `(setq ,pattern ,form)))
        (t (append (%loop-pattern-setqs (car pattern) `(car ,form))
                   (%loop-pattern-setqs (cdr pattern) `(cdr ,form))))))

(defmacro loop (&rest clauses)
  (if (and clauses (not (symbolp (car clauses))))
      `(block nil (%while t ,@clauses))
      (%loop-expand clauses)))

(defun %loop-word-p (x &rest names)
  (and x (symbolp x) (member (symbol-name x) names :test #'string=) t))

(defun %loop-expand (clauses)
  (let ((name nil) (bindings nil) (pre-tests nil) (body nil) (post-steps nil)
        (finally nil) (initially nil) (result-var nil) (result-tail nil) (result-form nil)
        (default-result nil) (it-var nil))
    (labels ((next () (pop clauses))
             (peek-is (&rest names) (apply #'%loop-word-p (car clauses) names))
             (compound-forms ()
               (let ((forms nil))
                 (%while (and clauses (consp (car clauses))) (push (next) forms))
                 (reverse forms)))
             (bind (var init) (push (list var init) bindings))
             (target (kind into)
               ;; The variable an accumulation goes to, created on first use; lists keep a
               ;; tail pointer so collect is linear.
               (let ((numeric (member kind '("sum" "summing" "count" "counting") :test #'string=)))
                 (cond (into (unless (assoc into bindings) (bind into (if numeric 0 nil))) into)
                       (t (unless result-var
                            (setq result-var (gensym "acc"))
                            (setq result-tail (gensym "tail"))
                            (bind result-var (if numeric 0 nil))
                            (bind result-tail nil))
                          result-var))))
             (accumulate (kind form into)
               (let* ((var (target kind into))
                      (tail (if into nil result-tail)))
                 (cond ((member kind '("collect" "collecting") :test #'string=)
                        (if tail
                            (let ((cell (gensym "cell")))
                              `(let ((,cell (list ,form)))
                                 (if ,tail (rplacd ,tail ,cell) (setq ,var ,cell))
                                 (setq ,tail ,cell)))
                            `(setq ,var (append ,var (list ,form)))))
                       ((member kind '("append" "appending" "nconc" "nconcing") :test #'string=)
                        (if tail
                            (let ((items (gensym "items")))
                              `(let ((,items (copy-list ,form)))
                                 (when ,items
                                   (if ,tail (rplacd ,tail ,items) (setq ,var ,items))
                                   (setq ,tail (last ,items)))))
                            `(setq ,var (append ,var ,form))))
                       ((member kind '("sum" "summing") :test #'string=)
                        `(setq ,var (+ ,var ,form)))
                       ((member kind '("count" "counting") :test #'string=)
                        `(when ,form (setq ,var (+ ,var 1))))
                       ((member kind '("maximize" "maximizing") :test #'string=)
                        (let ((g (gensym "x")))
                          `(let ((,g ,form)) (when (or (null ,var) (> ,g ,var)) (setq ,var ,g)))))
                       ((member kind '("minimize" "minimizing") :test #'string=)
                        (let ((g (gensym "x")))
                          `(let ((,g ,form)) (when (or (null ,var) (< ,g ,var)) (setq ,var ,g)))))
                       (t (error "loop: unknown clause ~a" kind)))))
             (conditional (word)
               (let* ((test (next))
                      (saved-it it-var)
                      (g (gensym "it")))
                 (setq it-var g)
                 (let ((then (parse-action)))
                   (%while (peek-is "and") (next) (setq then `(progn ,then ,(parse-action))))
                   (let ((else nil))
                     (when (peek-is "else")
                       (next)
                       (setq else (parse-action))
                       (%while (peek-is "and") (next) (setq else `(progn ,else ,(parse-action)))))
                     (when (peek-is "end") (next))
                     (setq it-var saved-it)
                     `(let ((,g ,test))
                        ,(if (string= word "unless") `(if ,g ,else ,then) `(if ,g ,then ,else)))))))
             (parse-action ()
               (let ((word (symbol-name (next))))
                 (cond ((string= word "do") `(progn ,@(compound-forms)))
                       ((member word '("when" "if" "unless") :test #'string=) (conditional word))
                       ((string= word "return")
                        (let ((form (next)))
                          `(return-from %loop-outer ,(if (and it-var (%loop-word-p form "it")) it-var form))))
                       (t (let* ((form (next))
                                 (form (if (and it-var (%loop-word-p form "it")) it-var form))
                                 (into (when (peek-is "into") (next) (next))))
                            (accumulate word form into))))))
             (numeric-for (var how)
               ;; how is from/upfrom/downfrom, or the first of to/below/... with start 0.
               (let ((start 0) (limit nil) (inclusive t) (step 1)
                     (down (string= how "downfrom")))
                 (if (member how '("from" "upfrom" "downfrom") :test #'string=)
                     (setq start (next))
                     (push (intern how) clauses))
                 (%while (peek-is "to" "upto" "below" "downto" "above" "by")
                   (let ((k (symbol-name (next))))
                     (cond ((string= k "by") (setq step (next)))
                           (t (setq limit (next))
                              (when (member k '("below" "above") :test #'string=) (setq inclusive nil))
                              (when (member k '("downto" "above") :test #'string=) (setq down t))))))
                 (let ((lim (gensym "limit")) (by (gensym "by")))
                   (bind var start)
                   (bind by step)
                   (when limit
                     (bind lim limit)
                     (push `(when (,(if down (if inclusive '< '<=) (if inclusive '> '>=)) ,var ,lim)
                              (return-from %loop-body nil))
                           pre-tests))
                   (push `(setq ,var (,(if down '- '+) ,var ,by)) post-steps))))
             (for-clause ()
               (let* ((pattern (next))
                      (how (symbol-name (next)))
                      (var (if (consp pattern) (gensym "item") pattern)))
                 (when (consp pattern)
                   (dolist (v (%loop-pattern-vars pattern)) (bind v nil)))
                 (cond
                   ((member how '("in" "on") :test #'string=)
                    (let ((tail (gensym "tail")) (list-form (next))
                          (step (when (peek-is "by") (next) (next))))
                      (bind tail list-form)
                      (bind var nil)
                      (push `(when (atom ,tail) (return-from %loop-body nil)) pre-tests)
                      (push `(setq ,var ,(if (string= how "in") `(car ,tail) tail)) pre-tests)
                      (push `(setq ,tail ,(if step `(funcall ,step ,tail) `(cdr ,tail))) post-steps)))
                   ((string= how "across")
                    (let ((vec (gensym "vec")) (i (gensym "i")))
                      (bind vec (next))
                      (bind i 0)
                      (bind var nil)
                      (push `(when (>= ,i (length ,vec)) (return-from %loop-body nil)) pre-tests)
                      (push `(setq ,var (aref ,vec ,i)) pre-tests)
                      (push `(setq ,i (1+ ,i)) post-steps)))
                   ((string= how "=")
                    (let ((init (next)))
                      (bind var nil)
                      (if (peek-is "then")
                          (let ((then (progn (next) (next))) (first (gensym "first")))
                            (bind first t)
                            (push `(setq ,var (if ,first ,init ,then)) pre-tests)
                            (push `(setq ,first nil) pre-tests))
                          (push `(setq ,var ,init) pre-tests))))
                   ((member how '("from" "upfrom" "downfrom" "to" "upto" "below" "downto" "above")
                            :test #'string=)
                    (numeric-for var how))
                   (t (error "loop: unsupported for clause ~a" how)))
                 (when (consp pattern)
                   (dolist (f (%loop-pattern-setqs pattern var)) (push f pre-tests))))))
      (when (peek-is "named") (next) (setq name (next)))
      (%while clauses
        (let ((word (if (and (car clauses) (symbolp (car clauses))) (symbol-name (car clauses)) nil)))
          (cond
            ((null word) (error "loop: unexpected ~s" (car clauses)))
            ((member word '("for" "as") :test #'string=)
             (next)
             (for-clause)
             (%while (peek-is "and") (next) (for-clause)))
            ((string= word "repeat")
             (next)
             (let ((n (gensym "n")))
               (bind n (next))
               (push `(when (<= ,n 0) (return-from %loop-body nil)) pre-tests)
               (push `(setq ,n (1- ,n)) pre-tests)))
            ((string= word "with")
             (next)
             (let ((var (next)))
               (bind var (when (peek-is "=") (next) (next))))
             (%while (peek-is "and")
               (next)
               (let ((var (next)))
                 (bind var (when (peek-is "=") (next) (next))))))
            ((string= word "while")
             (next)
             (push `(unless ,(next) (return-from %loop-body nil)) body))
            ((string= word "until")
             (next)
             (push `(when ,(next) (return-from %loop-body nil)) body))
            ((string= word "always")
             (next)
             (setq default-result t)
             (push `(unless ,(next) (return-from %loop-outer nil)) body))
            ((string= word "never")
             (next)
             (setq default-result t)
             (push `(when ,(next) (return-from %loop-outer nil)) body))
            ((string= word "thereis")
             (next)
             (let ((g (gensym "x")))
               (push `(let ((,g ,(next))) (when ,g (return-from %loop-outer ,g))) body)))
            ((string= word "finally")
             (next)
             (if (peek-is "return")
                 (progn (next) (setq result-form (next)))
                 (setq finally (append finally (compound-forms)))))
            ((string= word "initially")
             (next)
             (setq initially (append initially (compound-forms))))
            (t (push (parse-action) body)))))
      `(block ,name
         (block %loop-outer
           (let* ,(reverse bindings)
             ,@initially
             (block %loop-body
               (%while t
                 ,@(reverse pre-tests)
                 ,@(reverse body)
                 ,@(reverse post-steps)))
             ,@finally
             ,(or result-form result-var default-result)))))))
