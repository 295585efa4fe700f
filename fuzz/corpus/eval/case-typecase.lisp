(list (case 3 (1 'one) ((2 3) 'few) (otherwise 'many))
      (typecase "s" (integer 'int) (string 'str))
      (cond ((= 1 2) 'no) (t 'yes)))
