;;; ARPLACE in the plan language: where to stand to grasp an object, as a probability map
;;; learned from experience (the paper's Section V), and the location resolver that uses it.
;;; The maps themselves are computed in C++ (learning/arplace_lisp.cpp); this file turns
;;; designators and the plan layer's beliefs into their inputs. The parameters are defvars, so
;;; a program's setq made before this file loads (it loads on first need) is kept.

(defvar *arplace-samples* 100
  "Monte Carlo samples of the object's position per map (the paper's 100).")
(defvar *arplace-seed* 1
  "The seed of the Monte Carlo sampling and of arplace-sample: the same belief, the same map.")
(defvar *arplace-models* nil
  "The GSM files per arm, (:left FILE :right FILE); an arm left out uses the shipped model.")
(defvar *arplace-allow-extrapolation* nil
  "When true, an object outside a GSM's training range gets a map with a warning, not an error.")

;; The robot's pose covariance (xx xy yy) as localisation reports it (the plan layer's traced
;; fluent *robot-pose-covariance*, set by navigation); nil, no uncertainty, before any.
(defun %robot-pose-covariance ()
  (value *robot-pose-covariance*))

(defun %arplace-options ()
  (list :planes *supporting-planes* :robot-covariance (%robot-pose-covariance)
        :models *arplace-models* :samples *arplace-samples* :seed *arplace-seed*
        :extrapolate *arplace-allow-extrapolation* :threshold *optimized-location-threshold*))

;; The belief an object designator's last perception left: (position covariance).
(defun %object-belief (object who)
  (unless (and (designator-p object) (eq (designator-class object) 'object))
    (error 'type-error :format-control "~a: ~s is not an object designator"
                       :format-arguments (list who object)))
  (let* ((belief (current-desig object))
         (data (designator-data belief))
         (position (getf data :position)))
    (unless data
      (error "~a: the object ~a has not been perceived, so there is no belief to place it by"
             who (designator-summary belief)))
    (unless (and (consp position) (realp (first position)) (realp (second position)))
      (error "~a: the object ~a has no :position (x y z) in its data" who
             (designator-summary belief)))
    (list position (getf data :covariance))))

(defun arplace (object &key arm)
  "The ARPLACE map for grasping OBJECT (an object designator, placed by the belief its last
perception left) with ARM, :left or :right; with no arm, with the arm whose map is better."
  (unless (member arm '(nil :left :right))
    (error "arplace: the arm ~s is not :left, :right or nil (the better arm)" arm))
  (let ((belief (%object-belief object 'arplace)))
    (%arplace (first belief) (second belief) arm (%arplace-options))))

(defun arplace-joint (&rest objects)
  "The best joint place for grasping all OBJECTS (object designators) from one base pose, one
arm each: two values, the product map and the list of arms, one per object, in order."
  (when (null objects) (error "arplace-joint: no objects given"))
  (let ((joint (%arplace-joint (mapcar (lambda (o) (%object-belief o 'arplace-joint)) objects)
                               (%arplace-options))))
    (values (car joint) (cdr joint))))

(defun arplace-best (map)
  "Two values: the best pose (x y theta) in MAP, facing the table edge, and its probability."
  (let ((best (%arplace-best map)))
    (values (first best) (second best))))

;;; The location resolver: `(a location (to reach) (object ?o) (arm ?a))`, the arm optional,
;;; and `(a location (to reach) (object ?o1) (object ?o2) ...)` for one place to grasp them all
;;; from. Its first solution is the map's best pose, the next ones *arplace-solution-samples*
;;; poses drawn in proportion to probability; then the lower-priority resolvers' (FIXED).
;;; It declines (so well-in-reach answers) when *location-strategy* is :fixed, and when no
;;; supporting planes are known (*supporting-planes* is nil: no world, so no table to place the
;;; map by). An object off every known table, a bad covariance or a missing GSM is a
;;; designator-error naming the cause. An object a little outside a GSM's training range (the
;;; perceived position of a cup near the table's edge) gets an extrapolated map, with its
;;; warning on *error-output*, while *arplace-resolver-extrapolates* is true (the default): a
;;; plan should not fail its pick-up over a centimetre of perception noise; nil makes it a
;;; designator-error like the others. The designator it resolves records in its data
;;; (:probability P :arms ((OBJECT ARM) ...)): the best pose's probability of success and which
;;; arm grasps which object; location-arms and location-probability read them from any
;;; designator of its chain.

(defvar *arplace-solution-samples* 10
  "How many sampled poses follow the best one among an ARPLACE location's solutions.")

(defvar *arplace-resolver-extrapolates* t
  "When true, the resolver maps an object outside a GSM's training range, with a warning, and
optimized-action-location reasons about the place the resolver would have given.")

(defvar *arplace-reconsider-fraction* 0.8
  "Least commitment: after a closer look, the robot moves again when the new map gives the
pose it reached less than this fraction of the new map's best probability.")

(defun %location-objects (d)
  (mapcar #'second (remove-if-not (lambda (p) (eq (first p) 'object)) (desig-props d))))

;; The map and arm assignment for location designator D, or nil when ARPLACE does not apply;
;; a map that cannot be made is a designator-error.
(defun %location-arplace (d)
  (handler-case
      (let ((*arplace-allow-extrapolation*
              (or *arplace-allow-extrapolation* *arplace-resolver-extrapolates*)))
        (let ((found (%location-arplace-1 d)))
          (when found
            (dolist (w (arplace-warnings (first found)))
              (format *error-output* "warning: ARPLACE for ~a: ~a~%" (designator-summary d) w)))
          found))
    (error (e)
      (error 'designator-error :designator d :reason (format nil "ARPLACE: ~a" e)))))

(defun %location-arplace-1 (d)
  (let ((objects (%location-objects d)))
    (when (and (eq *location-strategy* :arplace)
               *supporting-planes*
               (eq (desig-prop-value d 'to) 'reach)
               objects
               (every (lambda (o) (and (designator-p o) (eq (designator-class o) 'object)))
                      objects))
      (if (rest objects)
          (multiple-value-bind (map arms) (apply #'arplace-joint objects)
            (list map (mapcar #'list objects arms)))
          (let ((map (arplace (first objects) :arm (desig-prop-value d 'arm))))
            (list map (list (list (first objects) (arplace-arm map)))))))))

(defun %arplace-resolver (d)
  (let ((found (%location-arplace d)))
    (when found
      (destructuring-bind (map arms) found
        (multiple-value-bind (best probability) (arplace-best map)
          (setf (designator-data d) (list :probability probability :arms arms))
          (when (> probability 0)
            (cons best
                  (let ((samples nil))
                    (dotimes (i *arplace-solution-samples*)
                      (push (arplace-sample map) samples))
                    (nreverse samples)))))))))

;; Reconsidering: the map from the belief as it is now, and whether POSE, where the robot
;; stands, is worth less than *arplace-reconsider-fraction* of its best.
(defun %arplace-reconsider (location pose)
  (let ((found (%location-arplace location)))
    (when (and found pose)
      (let ((map (first found)))
        (< (arplace-probability map (first pose) (second pose))
           (* *arplace-reconsider-fraction* (nth-value 1 (arplace-best map))))))))

(register-designator-resolver 'location 'arplace #'%arplace-resolver
                              :priority 10 :reconsider #'%arplace-reconsider)

(defun %location-data (d key)
  (%designator-check d key)
  (let ((chain (reverse (%chain-members d))))
    ;; D's own data, else that of the nearest older designator of its chain that has some.
    (dolist (m (member d chain))
      (when (designator-data m) (return (getf (designator-data m) key))))))

(defun location-arms (location)
  "For a location resolved by ARPLACE: ((OBJECT ARM) ...), the arm to grasp each object with."
  (%location-data location :arms))

(defun location-probability (location)
  "For a location resolved by ARPLACE: the probability of success at its best pose."
  (%location-data location :probability))

;; The options optimized-action-location computes its maps with: those of the resolver, so a
;; flaw is judged by the places the plan itself would take.
(defun %optimized-location-options ()
  (let ((*arplace-allow-extrapolation*
          (or *arplace-allow-extrapolation* *arplace-resolver-extrapolates*)))
    (%arplace-options)))

;;; Prolog: (optimized-action-location ?object-1 ?object-2 ?location) holds when the best
;;; joint place of the two objects (their beliefs in the trace) has a probability above this.
(defvar *optimized-location-threshold* 0.85
  "optimized-action-location holds only for joint places more likely than this to succeed.")
