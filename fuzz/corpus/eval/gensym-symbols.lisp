(list (gensym) (symbol-name 'abc) (intern "FOO") (make-symbol "u") (keywordp :k) (symbolp nil))
