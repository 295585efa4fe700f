;;; Designators, after CRAM's: symbolic descriptions of objects, locations and actions that a
;;; plan passes around and that resolvers turn into concrete values (a pose, a belief) only
;;; when needed. Designators describing the same entity are equated into a chain, newest last.

;;; The record. The equate chain is a hash table, not a structure, because the printer walks
;;; structures but prints hash tables opaquely: a chain holds the designators that hold it,
;;; so a structure there would make every designator print forever.
(defstruct designator
  id
  class
  description           ; ((key value) ...) in the order written
  data                  ; for perceived objects: (:name n :position (x y z) :covariance (xx xy yy))
  solution              ; the cached reference, valid when solution-source is non-nil
  solution-source       ; the resolver's name that gave the solution, or :data
  more-solutions        ; a memoised thunk giving the designator of the next solution, or nil
  chain)                ; the equate chain shared by all equated designators

(defvar *last-designator-id* 0)

(defun reset-designator-ids ()
  "Restarts designator ids at 1, so that repeated projections number their designators alike."
  (setq *last-designator-id* 0)
  nil)

(defun %designator-check (x who)
  (unless (designator-p x)
    (error 'type-error :format-control "~a: ~s is not a designator"
                       :format-arguments (list who x))))

;; defstruct names its keyword constructor make-designator, a name CRAM's API gives to
;; (make-designator class description) below; the closure keeps defstruct's.
(let ((make-record make-designator))
  (defun %new-designator (class description data)
    (let ((chain (make-hash-table :test 'eq))
          (d (funcall make-record :id (incf *last-designator-id*) :class class
                                  :description description :data data)))
      (setf (gethash :members chain) (list d))
      (setf (designator-chain d) chain)
      d)))

(defun %check-description (description who)
  (unless (and (listp description)
               (every (lambda (p) (and (consp p) (symbolp (car p)) (consp (cdr p)) (null (cddr p))))
                      description))
    (error 'type-error
           :format-control "~a: the description ~s is not a list of (key value) pairs"
           :format-arguments (list who description))))

(defun make-designator (class description)
  "Returns a new designator of CLASS (a symbol: object, location, action...) with
DESCRIPTION, a list of (key value) pairs."
  (unless (and class (symbolp class))
    (error 'type-error :format-control "make-designator: the class ~s is not a symbol"
                       :format-arguments (list class)))
  (%check-description description 'make-designator)
  (%new-designator class (copy-list description) nil))

;; A property value as a form: ?variables and list forms are evaluated, other symbols are
;; taken literally, and everything else evaluates to itself.
(defun %designator-property-form (property)
  (unless (and (consp property) (symbolp (car property)) (consp (cdr property))
               (null (cddr property)))
    (error "designator: the property ~s is not (key value)" property))
  (let ((value (cadr property)))
    `(list ',(car property)
           ,(cond ((and (symbolp value) value (not (keywordp value))
                        (let ((name (symbol-name value)))
                          (and (> (length name) 0) (char= (char name 0) #\?))))
                   value)
                  ((symbolp value) `',value)
                  (t value)))))

(defmacro an (class &rest properties)
  "(an object (type cup) (name ?name)): a new designator of CLASS with the properties in order."
  (unless (and class (symbolp class))
    (error "an: the designator class ~s is not a symbol" class))
  `(make-designator ',class (list ,@(mapcar #'%designator-property-form properties))))

(defmacro a (class &rest properties)
  "(a location (to reach) (object ?cup)): the same as an."
  `(an ,class ,@properties))

(defun desig-props (d)
  "The description of D: its (key value) pairs in order."
  (%designator-check d 'desig-props)
  (designator-description d))

(defun desig-prop-value (d key)
  "The value of KEY in D's description, or nil."
  (%designator-check d 'desig-prop-value)
  (cadr (assoc key (designator-description d))))

;;; Printing for messages: nested designators appear as #<designator ID CLASS DESCRIPTION>.
(defun %describe-value (x)
  (cond ((designator-p x) (designator-summary x))
        ((consp x)
         (let ((parts nil) (tail x))
           (%while (consp tail)
             (push (%describe-value (car tail)) parts)
             (setq tail (cdr tail)))
           (format nil "(~{~a~^ ~}~a)" (reverse parts)
                   (if tail (format nil " . ~a" (%describe-value tail)) ""))))
        (t (format nil "~s" x))))

(defun designator-summary (d)
  "A one-line string for D: #<designator ID CLASS DESCRIPTION>."
  (%designator-check d 'designator-summary)
  (format nil "#<designator ~d ~a ~a>" (designator-id d) (designator-class d)
          (%describe-value (designator-description d))))

;; Designators print as their summary (the printer asks the type's %print-function).
(%put 'designator '%print-function #'designator-summary)

;;; Equating.
(defun %chain-members (d) (gethash :members (designator-chain d)))

(defun first-desig (d)
  "The oldest designator equated with D."
  (%designator-check d 'first-desig)
  (car (%chain-members d)))

(defun current-desig (d)
  "The newest designator equated with D: the best current description of its entity."
  (%designator-check d 'current-desig)
  (car (last (%chain-members d))))

(defun desig-equal (a b)
  "True when A and B are in the same equate chain, i.e. describe the same entity."
  (%designator-check a 'desig-equal)
  (%designator-check b 'desig-equal)
  (eq (designator-chain a) (designator-chain b)))

(defun equate (parent child)
  "Makes CHILD's chain the newer descriptions of PARENT's entity: its designators follow
PARENT's newest one. Returns CHILD."
  (%designator-check parent 'equate)
  (%designator-check child 'equate)
  (when (desig-equal parent child)
    (error "equate: designators ~d and ~d are already equated"
           (designator-id parent) (designator-id child)))
  (let ((chain (designator-chain parent))
        (newer (%chain-members child)))
    (dolist (m newer) (setf (designator-chain m) chain))
    (setf (gethash :members chain) (append (gethash :members chain) newer))
    child))

(defun make-effective-designator (parent &key data (description nil description-p))
  "A new designator of PARENT's class bound to DATA (perception's belief, for objects),
described by DESCRIPTION (by default PARENT's), equated to PARENT as its newest description,
and returned."
  (%designator-check parent 'make-effective-designator)
  (if description-p
      (%check-description description 'make-effective-designator)
      (setq description (designator-description parent)))
  (let ((d (%new-designator (designator-class parent) (copy-list description) data)))
    (equate parent d)
    d))

;;; The condition for designators that cannot be resolved.
(define-condition designator-error (plan-failure)
  ((designator :initarg :designator :reader designator-error-designator)
   (reason :initarg :reason :initform "no resolver gives a solution"
           :reader designator-error-reason))
  (:report (lambda (c stream)
             (format stream "cannot resolve ~a: ~a"
                     (designator-summary (designator-error-designator c))
                     (designator-error-reason c)))))

;;; Resolvers: per class, tried by descending priority, then in registration order.
;;; Priorities are CRAM's location-generator priorities turned round: CRAM tries the smaller
;;; number first, here the larger one goes first (the shipped well-in-reach resolver is at 0,
;;; learning/'s ARPLACE resolver at 10). All applicable resolvers' solutions form one sequence,
;;; as CRAM appends its generators' lazy lists: next-solution goes on to the next resolver once
;;; one is exhausted. A resolver may also give a RECONSIDER function (see reconsider-location).
(defstruct designator-resolver class name function priority order reconsider)

(defvar *designator-resolvers* nil)
(defvar *designator-resolver-count* 0)

(defvar *designator-resolution-hook* nil
  "When non-nil, a function called with (designator solution) for every solution computed.")

;; The plan layer's own observer (50-goals.lisp records solutions in the trace), kept apart
;; from the user's hook so that neither replaces the other.
(defvar *designator-solution-recorder* nil)

(defun %designator-solved (d solution)
  (when *designator-solution-recorder* (funcall *designator-solution-recorder* d solution))
  (when *designator-resolution-hook* (funcall *designator-resolution-hook* d solution)))

(defun register-designator-resolver (class name function &key (priority 0) reconsider)
  "Registers FUNCTION, which takes a designator of CLASS and returns a list of solutions (nil
when it does not apply), as resolver NAME, tried before resolvers of a lower PRIORITY. A
resolver of the same class and name is replaced and keeps its place in the registration order.
RECONSIDER, when given, is a function of (designator pose-reached) that says whether a solution
it gave should be computed again now (reconsider-location). Returns NAME."
  (unless (and name (symbolp name))
    (error 'type-error :format-control "register-designator-resolver: the name ~s is not a symbol"
                       :format-arguments (list name)))
  (unless (functionp function)
    (error 'type-error :format-control "register-designator-resolver: ~s is not a function"
                       :format-arguments (list function)))
  (unless (or (null reconsider) (functionp reconsider))
    (error 'type-error :format-control "register-designator-resolver: the reconsider function ~s is not a function"
                       :format-arguments (list reconsider)))
  (unless (realp priority)
    (error 'type-error :format-control "register-designator-resolver: the priority ~s is not a number"
                       :format-arguments (list priority)))
  (let* ((old (find-if (lambda (r) (and (eq (designator-resolver-class r) class)
                                        (eq (designator-resolver-name r) name)))
                       *designator-resolvers*))
         (entry (make-designator-resolver
                 :class class :name name :function function :priority priority
                 :reconsider reconsider
                 :order (if old (designator-resolver-order old) (incf *designator-resolver-count*)))))
    (setq *designator-resolvers*
          (sort (cons entry (remove old *designator-resolvers*))
                (lambda (x y)
                  (or (> (designator-resolver-priority x) (designator-resolver-priority y))
                      (and (= (designator-resolver-priority x) (designator-resolver-priority y))
                           (< (designator-resolver-order x) (designator-resolver-order y)))))))
    name))

(defun %call-resolver (resolver d)
  (let ((solutions (funcall (designator-resolver-function resolver) d)))
    (unless (listp solutions)
      (error "designator resolver ~a returned ~s, not a list of solutions"
             (designator-resolver-name resolver) solutions))
    solutions))

;; The next solution after SOLUTIONS (from SOURCE) is exhausted, calling the RESOLVERS left
;; one at a time and only as needed. Values: solution, source, solutions left, resolvers
;; left, and whether one was found.
(defun %next-solution (d solutions source resolvers)
  (loop
    (when solutions
      (return (values (car solutions) source (cdr solutions) resolvers t)))
    (when (null resolvers)
      (return (values nil nil nil nil nil)))
    (let ((resolver (pop resolvers)))
      (setq solutions (%call-resolver resolver d)
            source (designator-resolver-name resolver)))))

(defun %memoized (thunk)
  (let ((done nil) (value nil))
    (lambda ()
      (unless done
        (setq value (funcall thunk) done t))
      value)))

;; Gives D its SOLUTION and a way to the next one: RESOLVED is the designator the resolvers
;; are called with; they continue after SOLUTIONS-LEFT of SOURCE, then RESOLVERS-LEFT.
(defun %settle (d solution source resolved solutions-left resolvers-left)
  (setf (designator-solution d) solution
        (designator-solution-source d) source
        (designator-more-solutions d)
        (%memoized
         (lambda ()
           (multiple-value-bind (next next-source next-left next-resolvers found)
               (%next-solution resolved solutions-left source resolvers-left)
             (when found
               (let ((successor (%new-designator (designator-class d)
                                                 (designator-description d) nil)))
                 (equate d successor)
                 (%settle successor next next-source resolved next-left next-resolvers)
                 successor))))))
  (%designator-solved d solution)
  solution)

(defun resolved-p (d)
  "True when D's solution has been computed."
  (%designator-check d 'resolved-p)
  (and (designator-solution-source d) t))

(defun reference (d)
  "D's solution, computed on the first call and cached: an object designator's data if it has
any, else the first solution of the applicable resolvers in order. Signals designator-error
when there is none."
  (%designator-check d 'reference)
  (cond ((designator-solution-source d) (designator-solution d))
        ((and (eq (designator-class d) 'object) (designator-data d))
         (setf (designator-solution d) (designator-data d)
               (designator-solution-source d) :data)
         (%designator-solved d (designator-data d))
         (designator-data d))
        (t (multiple-value-bind (solution source left resolvers found)
               (%next-solution d nil nil
                               (remove-if-not (lambda (r) (eq (designator-resolver-class r)
                                                              (designator-class d)))
                                              *designator-resolvers*))
             (unless found (error 'designator-error :designator d))
             (%settle d solution source d left resolvers)))))

(defun next-solution (d)
  "A new designator equated to D whose reference is the solution after D's, or nil when there
is none. Calling it again on D returns the same designator."
  (%designator-check d 'next-solution)
  (reference d)
  (let ((more (designator-more-solutions d)))
    (and more (funcall more))))

;;; Least commitment. A solution computed from a belief may be worth computing again once the
;;; belief changes (a closer look at the object): the resolver that gave LOCATION's solution
;;; decides, through its reconsider function, whether the robot, now at POSE, should move.
;;; When it says so, the answer is a new designator of LOCATION's description equated to it
;;; (its newest description, not yet resolved); else nil. Resolvers without a reconsider
;;; function (well-in-reach: FIXED commits to its first answer) never move the robot.
(defun reconsider-location (location pose)
  "A new location designator for LOCATION's description when the resolver that gave its
solution wants it computed again with the robot at POSE (x y theta); nil otherwise."
  (%designator-check location 'reconsider-location)
  (let* ((source (designator-solution-source location))
         (resolver (find-if (lambda (r) (and (eq (designator-resolver-class r)
                                                 (designator-class location))
                                             (eq (designator-resolver-name r) source)))
                            *designator-resolvers*))
         (reconsider (and resolver (designator-resolver-reconsider resolver))))
    (when (and reconsider (funcall reconsider location pose))
      (let ((fresh (%new-designator (designator-class location)
                                    (designator-description location) nil)))
        (equate (current-desig location) fresh)
        fresh))))

;;; Which resolvers answer `(a location (to reach) (object ?o))`: :arplace lets learning/'s
;;; ARPLACE resolver (priority 10) answer when it is installed; :fixed makes it decline, so the
;;; FIXED well-in-reach resolver below does. `rpl run --locations arplace|fixed` sets it.
(defvar *location-strategy* :arplace
  "How places to reach objects are chosen: :arplace (learned maps, the default) or :fixed.")

;;; The paper's FIXED baseline: stand at one fixed offset from the object, per arm.
(defparameter *well-in-reach-offsets*
  '((:left 0.15 -0.55 1.5708) (:right -0.15 -0.55 1.5708))
  "Per arm, (arm dx dy theta): the base pose relative to the object in the world frame, and
the base heading. The defaults suit the kitchen world, whose robot faces +y at the table.")

(defun well-in-reach-pose (position arm)
  "The base pose (x y theta) from which ARM reaches an object at POSITION (x y ...)."
  (let ((offset (cdr (assoc arm *well-in-reach-offsets*))))
    (unless offset
      (error "well-in-reach: no offset for arm ~s in *well-in-reach-offsets*" arm))
    (list (+ (first position) (first offset))
          (+ (second position) (second offset))
          (third offset))))

(defun %well-in-reach-resolver (d)
  (let ((object (desig-prop-value d 'object))
        (arm (or (desig-prop-value d 'arm) :left)))
    (when (and (eq (desig-prop-value d 'to) 'reach)
               (designator-p object)
               (eq (designator-class object) 'object)
               (assoc arm *well-in-reach-offsets*))
      (let* ((belief (current-desig object))
             (position (getf (designator-data belief) :position)))
        (unless (designator-data belief)
          (error 'designator-error :designator d
                 :reason (format nil "the object ~a has not been perceived"
                                 (designator-summary belief))))
        (unless (and (consp position) (realp (first position)) (realp (second position)))
          (error 'designator-error :designator d
                 :reason (format nil "the object ~a has no :position (x y z) in its data"
                                 (designator-summary belief))))
        (list (well-in-reach-pose position arm))))))

(register-designator-resolver 'location 'well-in-reach #'%well-in-reach-resolver)

;;; A place given as a base pose: (a location (pose '(x y theta))) is that pose. Plan
;;; transformations write the places they choose this way.
(defun %pose-location-resolver (d)
  (let ((pose (desig-prop-value d 'pose)))
    (when pose
      ;; Checked pair by pair, so that a dotted list is a designator error, not length's.
      (unless (and (consp pose) (consp (cdr pose)) (consp (cddr pose)) (null (cdddr pose))
                   (every #'realp pose))
        (error 'designator-error :designator d
               :reason (format nil "the pose ~s is not (x y theta)" pose)))
      (list pose))))

(register-designator-resolver 'location 'pose #'%pose-location-resolver)
