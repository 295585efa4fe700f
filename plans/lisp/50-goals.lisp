;;; Goals, achieve/perceive/at-location, and what the trace records about them. The plans that
;;; achieve goals are in plans/library/*.rpl.

;;; A run starts from a clean slate: designator ids restart (hosts reset their world too).
(add-run-start-hook #'reset-designator-ids)

;;; Every designator solution computed during a run is recorded.
(setq *designator-solution-recorder*
      (lambda (designator solution)
        (when (current-task)
          (%trace-event 'designator
                        :designator (designator-id designator)
                        :class (string-downcase (symbol-name (designator-class designator)))
                        :description (designator-description designator)
                        :solution solution))))

;;; Goals: (declare-goal NAME (OCCASION)) makes NAME a function of one occasion, e.g.
;;; (achieve '(entity-picked-up cup-1)); (def-goal (NAME PATTERN) BODY...) adds a way to
;;; achieve the occasions that match PATTERN, whose ?variables BODY sees bound. The first
;;; def-goal (in definition order) whose pattern matches runs; redefining a pattern replaces it.
(defvar *goal-methods* (make-hash-table))  ; goal name -> list of (pattern . function)

(defun %pattern-variables (pattern)
  (cond ((and (symbolp pattern) pattern (char= (char (symbol-name pattern) 0) #\?)) (list pattern))
        ((consp pattern) (remove-duplicates (append (%pattern-variables (car pattern))
                                                    (%pattern-variables (cdr pattern)))
                                            :from-end t))
        (t nil)))

;; The bindings ((?var . value) ...) under which PATTERN matches DATUM, or :no-match.
(defun %match-pattern (pattern datum bindings)
  (cond ((eq bindings :no-match) :no-match)
        ((and (symbolp pattern) pattern (char= (char (symbol-name pattern) 0) #\?))
         (let ((bound (assoc pattern bindings)))
           (cond ((null bound) (cons (cons pattern datum) bindings))
                 ((equal (cdr bound) datum) bindings)
                 (t :no-match))))
        ((consp pattern)
         (if (consp datum)
             (%match-pattern (cdr pattern) (cdr datum)
                             (%match-pattern (car pattern) (car datum) bindings))
             :no-match))
        ((equal pattern datum) bindings)
        (t :no-match)))

;; %match-pattern over code: where the code quotes an argument, (quote X), and the pattern does
;; not, the pattern is matched against X, so (achieve (entity-picked-up ?object)) matches the
;; code a goal task records, (achieve '(entity-picked-up #<designator>)).
(defun %match-code (pattern code &optional bindings)
  (cond ((eq bindings :no-match) :no-match)
        ((and (consp code) (eq (car code) 'quote) (consp (cdr code)) (null (cddr code))
              (not (and (consp pattern) (eq (car pattern) 'quote))))
         (%match-code pattern (cadr code) bindings))
        ((and (consp pattern) (consp code))
         (%match-code (cdr pattern) (cdr code) (%match-code (car pattern) (car code) bindings)))
        (t (%match-pattern pattern code bindings))))

(defmacro declare-goal (name lambda-list &rest documentation)
  (unless (= (length lambda-list) 1)
    (error "declare-goal ~s: a goal takes one occasion, e.g. (declare-goal achieve (occasion))" name))
  `(progn
     (unless (gethash ',name *goal-methods*) (setf (gethash ',name *goal-methods*) nil))
     (defun ,name (occasion)
       ,@(if (stringp (car documentation)) (list (car documentation)) nil)
       (%run-goal ',name occasion))
     ',name))

(defmacro def-goal ((name pattern) &body body)
  (let ((vars (%pattern-variables pattern)))
    `(progn
       (unless (nth-value 1 (gethash ',name *goal-methods*))
         (error "def-goal: ~s is not a declared goal (use declare-goal first)" ',name))
       (%add-goal-method ',name ',pattern
                         (lambda (bindings)
                           (let ,(mapcar (lambda (v) `(,v (cdr (assoc ',v bindings)))) vars)
                             ,@body)))
       ',name)))

(defun %add-goal-method (name pattern fn)
  (let* ((methods (gethash name *goal-methods*))
         (old (assoc pattern methods :test #'equal)))
    (if old
        (setf (cdr old) fn)
        (setf (gethash name *goal-methods*) (append methods (list (cons pattern fn)))))))

;; The first object designator in an occasion: what a goal is about.
(defun %goal-object (occasion)
  (cond ((and (designator-p occasion) (eq (designator-class occasion) 'object)) occasion)
        ((consp occasion) (or (%goal-object (car occasion)) (%goal-object (cdr occasion))))
        (t nil)))

;; The trace's goal event for the running task, which task-goal answers from. A goal task whose
;; code a transformation replaced records it too (see replace-task-code): it still stands for
;; its goal.
(defun %record-goal (goal)
  (%trace-event 'goal :goal (%trace-form goal) :object (%trace-form (%goal-object (second goal)))))

(defun %run-goal (name occasion)
  (let ((goal (list name occasion)))
    (dolist (method (gethash name *goal-methods*)
                    (error "no def-goal of ~s matches ~s" name (%trace-form occasion)))
      (let ((bindings (%match-pattern (car method) occasion nil)))
        (unless (eq bindings :no-match)
          (return
            (%run-children :seq (list (list 'goal goal))
                           (list (lambda ()
                                   (%record-goal goal)
                                   (funcall (cdr method) bindings)))
                           (list (list name (list 'quote occasion)))
                           nil)))))))

(declare-goal achieve (occasion)
  "(achieve OCCASION): makes OCCASION hold, e.g. (achieve `(entity-picked-up ,cup)).")
(declare-goal perceive (object)
  "(perceive OBJECT-DESIGNATOR): finds the object and returns a designator bound to the belief.")

;;; The robot's belief about where its base is, (x y theta), and the covariance of its (x, y) as
;;; (xx xy yy), as localisation reports them; kept up to date by navigation. *robot-pose-goal*
;;; is the goal the robot last arrived at: the belief lands near it, not on it.
(defvar *robot-pose* (make-fluent :name 'robot-pose :value nil :traced t))
(defvar *robot-pose-covariance* (make-fluent :name 'robot-pose-covariance :value nil :traced t))
(defvar *robot-pose-goal* nil)

;;; What the robot's map knows of the tables that objects stand on: a list of
;;; (:name NAME :centre (x y) :yaw YAW :length L :width W :height H), the centre of each table's
;;; top in the world, its yaw, its length along its own x axis, its width across, and its top's
;;; height. A projection fills it from the world file (sim/projection.cpp); a robot, from its
;;; map. Every run records it in its trace's header ("supporting-planes"), so that a saved trace
;;; can be reasoned about without the world file, as can the run's *location-strategy*
;;; ("locations").
(defvar *supporting-planes* nil
  "The tables objects stand on: ((:name n :centre (x y) :yaw r :length l :width w :height h) ...).")

(add-run-start-hook
 (lambda ()
   (%set-run-header "supporting-planes" *supporting-planes*)
   (%set-run-header "locations" *location-strategy*)))

(defun %set-robot-pose (pose &optional covariance goal)
  (setf *robot-pose-goal* goal)
  (setf (value *robot-pose-covariance*) covariance)
  (setf (value *robot-pose*) pose))

;; Poses (x y theta) closer than a centimetre and a hundredth of a radian are the same place.
(defun same-pose-p (a b)
  (and a b
       (< (abs (- (first a) (first b))) 0.01)
       (< (abs (- (second a) (second b))) 0.01)
       (< (abs (- (third a) (third b))) 0.01)))

(defmacro at-location (location &body body)
  "Runs BODY with the robot at LOCATION (a location designator), navigating there first unless
it is there already; fails when the location cannot be resolved or reached."
  `(%at-location ,location (lambda () ,@body) '(progn ,@body)))

(defun %at-location (location thunk code)
  (unless (and (designator-p location) (eq (designator-class location) 'location))
    (error 'type-error :format-control "at-location: ~s is not a location designator"
           :format-arguments (list location)))
  (%run-children
   :seq (list (list 'at-location location))
   (list (lambda ()
           (let ((pose (reference location)))
             (unless (or (same-pose-p pose *robot-pose-goal*)
                         (same-pose-p pose (value *robot-pose*)))
               (achieve `(robot-at ,location)))
             (%trace-event 'at-location :designator (designator-id location)
                           :resolved pose :reached (value *robot-pose*))
             (funcall thunk))))
   (list code)
   nil))
