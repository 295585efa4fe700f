(loop (setq x 1))
