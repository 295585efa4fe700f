(with-retry-counters ((again 2))
  (with-failure-handling ((plan-failure (e) (declare (ignore e)) (do-retry again (retry))))
    (fail 'navigation-failure)))
