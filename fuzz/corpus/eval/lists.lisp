(list (append '(1) '(2 3)) (nth 2 '(a b c)) (last '(1 2 3)) (assoc 'b '((a . 1) (b . 2)))
      (member 2 '(1 2 3)) (list-length '(1 2)) (copy-list '(1 2)) (nreverse (list 1 2 3)))
