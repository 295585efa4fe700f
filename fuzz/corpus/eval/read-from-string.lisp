(list (read-from-string "(a . b)") (prin1-to-string '(1 "two" #\3 4.0)) (read-from-string "#(1 2) rest" t nil :start 0))
