(format nil "~{~a" '(1 2))
(format nil "~d")
(format nil "~,1000f" 1.5)
