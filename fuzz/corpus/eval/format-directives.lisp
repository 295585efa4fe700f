(list (format nil "~a ~s ~d ~f ~,2f~%" "x" "y" 42 3.5 2.71828)
      (format nil "~{~a~^, ~}" '(1 2 3))
      (format nil "~A|~S|~D" 'sym "str" -7))
