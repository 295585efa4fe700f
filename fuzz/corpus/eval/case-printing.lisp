(list (prin1-to-string '|Foo Bar|) (princ-to-string "s") (write-to-string 1.5e20) '|a|b '\( (symbol-name :Key))
