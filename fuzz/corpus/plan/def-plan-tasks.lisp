(def-plan fetch (x) (wait-duration 1) (list 'got x))
(par (fetch 'cup) (fetch 'plate))
(task-tree)
