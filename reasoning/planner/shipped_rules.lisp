;;;; The shipped transformation rules.

;; The paper's Section VI.C: two pick-ups that could be done from one place are both done from
;; the joint place L3 that optimized-action-location found, each with the arm it assigned.
(def-transformation-rule merge-pick-up-locations
  :fixes unoptimized-locations
  :input ((?task-1 (achieve (entity-picked-up ?cup-1)))
          (?task-2 (achieve (entity-picked-up ?cup-2))))
  :transformation ((?place (getf ?optimized-location :pose))
                   (?arm-1 (second (assoc ?object-1 (getf ?optimized-location :arms))))
                   (?arm-2 (second (assoc ?object-2 (getf ?optimized-location :arms)))))
  :output ((?task-1 (achieve `(entity-picked-up ,?cup-1 ,?arm-1 ,(a location (pose ?place)))))
           (?task-2 (achieve `(entity-picked-up ,?cup-2 ,?arm-2 ,(a location (pose ?place)))))))
