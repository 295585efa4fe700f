(define-condition my-error (error) ((code :initarg :code :reader my-code)))
(handler-case (error 'my-error :code 42) (my-error (e) (my-code e)))
