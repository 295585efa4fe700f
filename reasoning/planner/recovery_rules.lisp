;;;; Shipped rules that fix failures and misperceptions: a grasp that failed is re-planned from a
;;;; better place of the object's ARPLACE (or with the other arm), and a grasp made on a belief
;;;; far from the truth gets a closer look first.

;;; Re-planning a failed grasp.

(defvar *better-place-margin* 0.1
  "How much more probable of success than the place a grasp failed from a place of the object's
ARPLACE must be for regrasp-from-better-place to choose it.")

(defun %other-arm (arm)
  (if (eq arm :left) :right :left))

(defun better-grasp-place (object arm stood)
  "Where to grasp OBJECT (an object designator, judged by its current belief) after a grasp with
ARM from STOOD, a base pose (x y theta), failed: (ARM POSE PROBABILITY), the best place of ARM's
ARPLACE when it is *better-place-margin* more probable than STOOD, else the other arm's best
place when that is; an error when neither is."
  (let* ((same (arplace object :arm arm))
         (here (arplace-probability same (first stood) (second stood))))
    (dolist (map (list same (arplace object :arm (%other-arm arm)))
                 (error "no place of ~a's ARPLACE, with either arm, is ~a more probable than ~,2f, the failed grasp's from ~s"
                        (%trace-form object) *better-place-margin* here stood))
      (multiple-value-bind (pose probability) (arplace-best map)
        (when (> probability (+ here *better-place-margin*))
          (return (list (arplace-arm map) pose probability)))))))

;; A grasp that failed (the detected flaw's task is the object-in-hand goal) is re-planned in
;; the outermost pick-up around it, the user's own: that pick-up is done from the best place of
;; the object's ARPLACE, so neither the failure nor the plan's recovery from it recurs.
(def-transformation-rule regrasp-from-better-place
  :fixes detected-flaw
  :where (and (task-goal ?task (achieve (object-in-hand ?object ?arm)))
              (task-location ?task ?stood)
              (subtask+ ?pick-up ?task)
              (task-goal ?pick-up (achieve (entity-picked-up ?object . ?_)))
              (thnot (and (subtask+ ?outer ?pick-up)
                          (task-goal ?outer (achieve (entity-picked-up ?object . ?_))))))
  :input ((?pick-up (achieve (entity-picked-up ?cup . ?how))))
  :transformation ((?better (better-grasp-place ?cup ?arm ?stood))
                   (?new-arm (first ?better))
                   (?place (second ?better)))
  :output ((?pick-up (achieve `(entity-picked-up ,?cup ,?new-arm ,(a location (pose ?place)))))))

;;; Grasping on a belief far from the truth.

(defvar *misperception-distance* 0.025
  "How far, in metres, a grasp may aim off the object before misperceived-grasp calls it a
misperception: the gripper's margin beside a cup.")

(defun grasp-aim-error (belief believed-base true-base truth)
  "How far, in metres, a grasp at BELIEF (x y ...) aims off TRUTH (x y ...): the arm plans from
BELIEVED-BASE and acts from TRUE-BASE (each (x y theta)), so it reaches BELIEF moved with the
base's error. A belief perceived from where the robot stands carries that error too, so a closer
look cancels it."
  (destructuring-bind (bx by bt) believed-base
    (destructuring-bind (tx ty tt) true-base
      (let* ((dx (- (first belief) bx)) (dy (- (second belief) by))
             (lx (+ (* (cos bt) dx) (* (sin bt) dy)))
             (ly (- (* (cos bt) dy) (* (sin bt) dx)))
             (ax (+ tx (- (* (cos tt) lx) (* (sin tt) ly))))
             (ay (+ ty (* (sin tt) lx) (* (cos tt) ly))))
        (sqrt (+ (expt (- ax (first truth)) 2) (expt (- ay (second truth)) 2)))))))

(defun misperceived-p (aim-error)
  "Whether a grasp that aimed AIM-ERROR metres off its object was made on a misperception."
  (> aim-error *misperception-distance*))

;; A grasp whose belief about its object, the last one before the grasp, was so far from the
;; truth (a projection's grasp events know it) that the grasp aimed beside the object, whether
;; or not it happened to close on it. The innermost object-in-hand task is the grasp's.
(def-behavior-flaw misperceived-grasp
  :specializes misperception-flaw
  :flaw (and (task-goal ?task (achieve (object-in-hand ?object ?arm)))
             (thnot (and (subtask+ ?task ?inner)
                         (task-goal ?inner (achieve (object-in-hand ?object ?_)))))
             (task-started-at ?task ?start)
             (task-ended-at ?task ?end)
             (object-truth ?object ?truth ?grasped-at)
             (>= ?grasped-at ?start)
             (<= ?grasped-at ?end)
             (belief-at ?object ?belief ?_ ?believed-at)
             (<= ?believed-at ?grasped-at)
             (thnot (and (belief-at ?object ?_ ?_ ?later)
                         (< ?believed-at ?later)
                         (<= ?later ?grasped-at)))
             (holds (fluent-value robot-pose ?believed-base) (at ?grasped-at))
             (occurs (location-changed robot ?true-base) ?moved-at)
             (<= ?moved-at ?grasped-at)
             (thnot (and (occurs (location-changed robot ?_) ?moved-later)
                         (< ?moved-at ?moved-later)
                         (<= ?moved-later ?grasped-at)))
             (lisp-fun grasp-aim-error ?belief ?believed-base ?true-base ?truth ?aim-error)
             (lisp-pred misperceived-p ?aim-error)))

;; A closer look before the grasp: the object is perceived again from where the robot stands,
;; and the grasp aims at that belief.
(def-transformation-rule look-before-grasping
  :fixes misperceived-grasp
  :input ((?task (achieve (object-in-hand ?cup ?hand))))
  :output ((?task (achieve `(object-in-hand ,(perceive ?cup) ,?hand)))))
