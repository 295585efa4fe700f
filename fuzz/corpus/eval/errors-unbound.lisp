(progn (print 'before) undefined-var)
