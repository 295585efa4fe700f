(list #\a #\Space #\Newline (char-code #\A) (code-char 97) (char-upcase #\b) (alpha-char-p #\1))
