(let ((log nil))
  (catch 'out (unwind-protect (throw 'out 1) (push 'cleanup log)))
  (block b (unwind-protect (return-from b 2) (push 'again log)))
  log)
