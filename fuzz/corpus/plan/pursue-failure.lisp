(pursue (progn (wait-duration 3) 'late)
        (progn (wait-duration 1) (fail "lost sight of ~a" 'cup-1)))
