;;;; The shipped behaviour flaw classes (the paper's Section VI.B) and the paper's Listing 1.
;;;; A user's file adds classes below these with def-behavior-flaw :specializes.

(%define-flaw-class 'behavior-flaw nil nil "reasoning/planner/flaw_classes.lisp")

;; A failure the plan itself saw: a task that failed while none of its subtasks did, so a
;; failure that travelled up the task tree is found once, where it started.
(def-behavior-flaw detected-flaw
  :specializes behavior-flaw
  :flaw (and (task-outcome ?task :failed)
             (thnot (and (subtask ?task ?child) (task-outcome ?child :failed)))))

;; Flaws the plan did not notice, found only in the trace.
(def-behavior-flaw undetected-flaw :specializes behavior-flaw)
(def-behavior-flaw performance-flaw :specializes undetected-flaw)
(def-behavior-flaw collision-flaw :specializes undetected-flaw)
(def-behavior-flaw misperception-flaw :specializes undetected-flaw)

;; The paper's Listing 1: two pick-ups that could be done from one joint place.
(def-behavior-flaw unoptimized-locations
  :specializes performance-flaw
  :flaw (and
    (task-goal ?task-1
      (achieve (entity-picked-up ?object-1)))
    (task-goal ?task-2
      (achieve (entity-picked-up ?object-2)))
    (thnot (== ?task-1 ?task-2))
    (optimized-action-location
      ?object-1 ?object-2
      ?optimized-location)))
