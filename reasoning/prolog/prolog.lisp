;;;; The Lisp side of the Prolog engine: the fact-group macros, and the library predicates that
;;;; are best written in Prolog itself (they backtrack). Loaded by install_prolog.

(defmacro def-fact-group (name extendable &body clauses)
  "Defines (or, evaluated again, redefines) a group of clauses (<- (HEAD ...) BODY...).
EXTENDABLE names the predicates this group may share with other fact groups."
  `(%def-fact-group ',name ',extendable ',clauses nil))

(defmacro <- (&rest clause)
  (error "<- ~s: clauses can only be defined inside def-fact-group" clause))

(%def-fact-group 'prolog-library nil
  '((<- (member ?x (?h . ?t)) (%member ?t ?x ?h))
    ;; The tail goes first, so first-argument indexing leaves no choicepoint at the last element.
    (<- (%member ?_ ?x ?x))
    (<- (%member (?h . ?t) ?x ?_) (%member ?t ?x ?h))

    (<- (append nil ?l ?l))
    (<- (append (?h . ?t) ?l (?h . ?r)) (append ?t ?l ?r))

    (<- (nth ?n ?l ?e) (bound ?n) (cut) (%nth ?n ?l ?e))
    (<- (nth ?n ?l ?e) (%nth-enum ?l ?e 0 ?n))
    (<- (%nth-enum (?e . ?_) ?e ?i ?i))
    (<- (%nth-enum (?_ . ?t) ?e ?i ?n) (is ?j (+ ?i 1)) (%nth-enum ?t ?e ?j ?n))

    (<- (bagof ?t ?g ?l) (%bagof-split ?t ?g ?w ?goal) (%bagof ?w ?t ?goal ?l))
    (<- (%bagof nil ?t ?goal ?l) (cut) (findall ?t ?goal ?l) (thnot (== ?l nil)))
    (<- (%bagof ?w ?t ?goal ?l)
        (findall (?w . ?t) ?goal ?pairs)
        (%bagof-groups ?pairs ?groups)
        (member (?w . ?l) ?groups))
    (<- (setof ?t ?g ?s) (bagof ?t ?g ?l) (sort ?l ?s)))
  t)

;;; CRAM's library predicates (cram_prolog's prolog-facts and built-in predicates), with the
;;; Lisp they call. slot-value and instance-of work on defstruct instances and conditions.

(defun %prolog-structure-p (object) (%struct-typep object (type-of object)))

(defun %prolog-slot-initarg (slot)
  (if (keywordp slot) slot (intern (concatenate 'string ":" (symbol-name slot)))))

(defun %prolog-struct-slot-index (object slot)
  (let ((index (position slot (get (type-of object) '%struct-slots))))
    (if index
        (+ index 1)
        (error "slot-value: ~s has no slot ~s" (type-of object) slot))))

(defun %prolog-slot-value (object slot)
  (cond ((conditionp object)
         (let ((value (condition-slot object (%prolog-slot-initarg slot) '%no-value)))
           (if (eq value '%no-value)
               (error "slot-value: the condition ~s has no value in slot ~s"
                      (condition-type object) slot)
               value)))
        ((%prolog-structure-p object)
         (%struct-ref object (type-of object) (%prolog-struct-slot-index object slot)))
        (t (error "slot-value: ~s has no slots (it is neither a structure nor a condition)"
                  object))))

(defun %prolog-set-slot-value (object slot value)
  (cond ((conditionp object)
         (error "slot-value: the slots of condition ~s are read-only" (condition-type object)))
        ((%prolog-structure-p object)
         (%struct-set object (type-of object) (%prolog-struct-slot-index object slot) value))
        (t (error "slot-value: ~s has no slots (it is neither a structure nor a condition)"
                  object))))

(defun %prolog-make-instance (type)
  (cond ((and (symbolp type) (%prolog-condition-type-p type)) (make-condition type))
        ((and (symbolp type) (not (eq (get type '%struct-slots '%none) '%none)))
         (funcall (intern (concatenate 'string "make-" (symbol-name type)))))
        (t (error "instance-of: ~s names no structure or condition type" type))))

;; filter-bindings takes any number of goals: one clause per count. The goals run on a copy,
;; so only the variables of VARS see their bindings.
(defun %filter-bindings-clause (n)
  (let ((goals nil) (copies nil))
    (dotimes (k n)
      (push (intern (format nil "?goal-~a" k)) goals)
      (push (intern (format nil "?copy-~a" k)) copies))
    `(<- (filter-bindings ?vars ,@(reverse goals))
         (%copy-term (?vars ,@(reverse goals)) (?vars-copy ,@(reverse copies)))
         (call (and ,@(reverse copies)))
         (= ?vars ?vars-copy))))

(%def-fact-group 'prolog-cram-library nil
  (append
   '((<- (subset ?subset ?set) (forall (member ?x ?subset) (member ?x ?set)))

     ;; Proves PATTERN once for each solution of GENERATOR, in one conjunction: unlike
     ;; forall, the pattern's other variables must take one value across all of them.
     (<- (every ?generator ?pattern)
         (%term-variables ?generator ?vars)
         (findall ?vars ?generator ?solutions)
         (%every ?solutions ?vars ?pattern))
     (<- (%every nil ?_ ?_))
     (<- (%every (?values . ?rest) ?vars ?pattern)
         (%instance ?vars ?pattern ?values ?goal)
         (call ?goal)
         (%every ?rest ?vars ?pattern))

     (<- (reduce ?function ?list ?result) (bound ?list) (lisp-fun reduce ?function ?list ?result))

     (<- (symbol-value ?symbol ?value) (lisp-fun symbol-value ?symbol ?value))
     (<- (set-symbol-value ?symbol ?value) (lisp-fun set ?symbol ?value ?_))

     ;; slot-value reads into an unbound ?value and writes a bound one; get-slot-value only
     ;; reads, so a bound ?value is compared.
     (<- (slot-value ?object ?slot ?value)
         (bound ?object) (bound ?slot) (not (bound ?value))
         (lisp-fun %prolog-slot-value ?object ?slot ?value))
     (<- (slot-value ?object ?slot ?value)
         (bound ?object) (bound ?slot) (bound ?value)
         (lisp-fun %prolog-set-slot-value ?object ?slot ?value ?_))
     (<- (get-slot-value ?object ?slot ?value)
         (bound ?object) (bound ?slot)
         (lisp-fun %prolog-slot-value ?object ?slot ?value))

     ;; With an unbound object, makes one (defstruct's make-TYPE, or make-condition).
     (<- (instance-of ?type ?object)
         (bound ?type) (not (bound ?object))
         (lisp-fun %prolog-make-instance ?type ?object))
     (<- (instance-of ?type ?object) (lisp-type ?object ?type)))
   (let ((clauses nil))
     (dotimes (k 15) (push (%filter-bindings-clause (+ k 1)) clauses))
     clauses))
  t)
