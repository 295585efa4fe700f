(defvar *f* (make-fluent :name 'f :value nil))
(wait-for *f* :timeout 2)
(wait-for (fl< (make-fluent :value 3) 2) :timeout 1)
