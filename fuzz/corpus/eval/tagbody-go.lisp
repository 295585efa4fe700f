(let ((i 0) (acc nil)) (block done (loop (when (> i 5) (return-from done acc)) (push i acc) (incf i))))
