(list (string-upcase "hello") (subseq "abcdef" 1 3) (concatenate 'string "a" "b")
      (char "xyz" 1) (string= "a" "a") (length "four") (reverse "abc") (search "cd" "abcde"))
