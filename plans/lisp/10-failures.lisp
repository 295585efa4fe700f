;;; Plan failures: the condition hierarchy plans signal and handle. Plans extend it with
;;; define-condition, e.g. (define-condition cup-slipped (manipulation-failure) ()).

(define-condition plan-failure (error) ())
