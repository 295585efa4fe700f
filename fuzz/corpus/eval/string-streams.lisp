(list (with-output-to-string (s) (princ "a" s) (prin1 "b" s) (terpri s))
      (with-input-from-string (in "1 2") (read in)))
