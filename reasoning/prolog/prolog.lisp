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
