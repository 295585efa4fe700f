;;;; The planning loop (the paper's Section VI.B): project the plan under several seeds, find
;;;; its behaviour flaws, apply the rules that fix them, project each candidate under the same
;;;; seeds, and keep the best candidate that is faster on average and succeeds as often, until
;;;; nothing is left to fix, no rule helps, the iterations run out or the time is up.

;;; A condition that ended a run is code that cannot run (a transformation's, say) unless it is
;;; a plan failure, which is a result.
(defun %code-error-p (condition)
  (not (typep (if (typep condition 'task-error) (task-error-original condition) condition)
              'plan-failure)))

;;; One projection: (:seed S :status :succeeded|:failed|:error :duration SECONDS :message M
;;; :warnings TEXT). What the run wrote on *error-output* (ARPLACE's extrapolation warnings) is
;;; kept in the report rather than repeated for every seed. Tasks see global values, so the
;;; capture is a setq undone however the run ends, not a let.
(defun %project-once (plan seed)
  (projection-seed seed)
  (let* ((outcome nil)
         (saved *error-output*)
         (capture (make-string-output-stream))
         (warnings
           (unwind-protect
                (progn
                  (setq *error-output* capture)
                  (setq outcome
                        (handler-case
                            (progn (funcall plan) (list :status :succeeded :message nil))
                          (serious-condition (c)
                            (list :status (if (%code-error-p c) :error :failed)
                                  :message (format nil "~a" c)))))
                  (get-output-stream-string capture))
             (setq *error-output* saved))))
    (list* :seed seed :duration (sim-time)
           :warnings (and (> (length warnings) 0) warnings)
           outcome)))

(defun %warning-count (runs)
  (count-if (lambda (r) (getf r :warnings)) runs))

(defun %mean (numbers)
  (if numbers (/ (reduce #'+ numbers) (length numbers)) 0.0))

;;; A flaw as the report keeps it: plain data, which outlives the run it was found in.
(defun %flaw-summary (flaw seed)
  (list :class (flaw-class flaw) :classes (flaw-classes flaw) :tasks (flaw-tasks flaw)
        :bindings (flaw-bindings flaw) :seed seed :source (flaw-source flaw)))

;;; One evaluation of the plan as BASE (the replacements in place before planning) and
;;; REPLACEMENTS make it: a projection per seed and, after each, the flaws no earlier seed's
;;; run showed, with what each rule makes of them, applied at once while that run's trace and
;;; code tree are the live ones. :complete is nil when the deadline came first.
(defun %evaluate-plan (plan base replacements seeds rules deadline)
  (%set-code-replacements base)
  (install-replacements replacements)
  (let ((runs nil) (flaws nil) (candidates nil) (seen nil) (complete t))
    (dotimes (i seeds)
      (when (> (%planner-seconds) deadline)
        (setq complete nil)
        (return))
      (let ((run (%project-once plan (+ i 1))))
        (push run runs)
        (unless (eq (getf run :status) :error)
          (dolist (flaw (find-flaws :live))
            (let ((key (cons (flaw-class flaw) (flaw-tasks flaw))))
              (unless (member key seen :test #'equal)
                (push key seen)
                (let ((summary (%flaw-summary flaw (getf run :seed))))
                  (push summary flaws)
                  (dolist (rule (rules-fixing flaw))
                    (when (member rule rules)
                      (push (list* :rule rule :flaw summary
                                   (call-with-trace
                                    :live (lambda () (apply-transformation-rule rule flaw))))
                            candidates))))))))))
    (setq runs (nreverse runs))
    (list :replacements replacements
          :runs runs
          :mean-duration (%mean (mapcar (lambda (r) (getf r :duration)) runs))
          :success-rate (if runs
                            (/ (count :succeeded runs :key (lambda (r) (getf r :status)))
                               (float (length runs)))
                            0.0)
          :error (find :error runs :key (lambda (r) (getf r :status)))
          :complete complete
          :flaws (nreverse flaws)
          :candidates (nreverse candidates))))

(defun %evaluation-summary (evaluation)
  (list :mean-duration (getf evaluation :mean-duration)
        :success-rate (getf evaluation :success-rate)
        :durations (mapcar (lambda (r) (getf r :duration)) (getf evaluation :runs))
        :statuses (mapcar (lambda (r) (string-downcase (symbol-name (getf r :status))))
                          (getf evaluation :runs))
        :messages (mapcar (lambda (r) (getf r :message)) (getf evaluation :runs))
        :warnings (mapcar (lambda (r) (getf r :warnings)) (getf evaluation :runs))))

;;; The plan's replacements with NEW ones on top (a path replaced again keeps the newest).
(defun %merge-replacements (old new)
  (append (remove-if (lambda (r)
                       (find (getf r :path) new :key (lambda (n) (getf n :path)) :test #'equal))
                     old)
          new))

(defun %same-replacement-p (a b)
  (and (equal (getf a :path) (getf b :path))
       (equal (getf a :code) (getf b :code))
       (equal (getf a :matching) (getf b :matching))))

(defun %adds-nothing-p (current new)
  (every (lambda (n) (find n current :test #'%same-replacement-p)) new))

;;; Whether CANDIDATE's evaluation improves on CURRENT's: faster on average, succeeding as often.
(defun %improves-p (candidate current)
  (and (getf candidate :complete)
       (not (getf candidate :error))
       (< (getf candidate :mean-duration) (- (getf current :mean-duration) 1e-9))
       (>= (getf candidate :success-rate) (getf current :success-rate))))

(defun %percent (rate) (round (* 100 rate)))

(defun %say (stream control &rest arguments)
  (when stream (apply #'format stream control arguments)))

(defun %describe-flaw (flaw)
  (format nil "~a~@[ at task~p ~{~a~^ ~}~]" (getf flaw :class)
          (and (getf flaw :tasks) (length (getf flaw :tasks))) (getf flaw :tasks)))

(defun %candidate-verdict (candidate current evaluation)
  (cond ((not (getf evaluation :complete)) (values :timed-out "the time ran out while projecting it"))
        ((getf evaluation :error)
         (values :rejected
                 (format nil "its code fails to run (seed ~a): ~a"
                         (getf (getf evaluation :error) :seed)
                         (getf (getf evaluation :error) :message))))
        ((%improves-p evaluation current) (values :improves nil))
        ((< (getf evaluation :success-rate) (getf current :success-rate))
         (values :rejected (format nil "it succeeds less often (~a% against ~a%)"
                                   (%percent (getf evaluation :success-rate))
                                   (%percent (getf current :success-rate)))))
        (t (values :rejected
                   (format nil "it is not faster (~,2f s against ~,2f s)"
                           (getf evaluation :mean-duration) (getf current :mean-duration))))))

;;; One planning run's fixed parts: what is planned, with what, until when; and how many
;;; projections it has made.
(defstruct %planning plan base seeds rules deadline stream (projections 0))

(defun %evaluate (planning replacements)
  (let ((e (%evaluate-plan (%planning-plan planning) (%planning-base planning) replacements
                           (%planning-seeds planning) (%planning-rules planning)
                           (%planning-deadline planning))))
    (incf (%planning-projections planning) (length (getf e :runs)))
    e))

(defun %check-planning-arguments (plan seeds timeout max-iterations rules stream)
  (unless (member plan *top-level-plans*)
    (error "plan-transformationally: ~s is not a top-level plan (the plans: ~{~a~^ ~})"
           plan *top-level-plans*))
  (unless (fboundp 'projection-seed)
    (error "plan-transformationally: there is no world to project in; (use-world FILE) first"))
  (unless (and (integerp seeds) (> seeds 0))
    (error "plan-transformationally: :seeds must be a positive whole number, not ~s" seeds))
  (unless (and (realp timeout) (> timeout 0))
    (error "plan-transformationally: :timeout must be a positive number of seconds, not ~s"
           timeout))
  (unless (and (integerp max-iterations) (>= max-iterations 0))
    (error "plan-transformationally: :max-iterations must be a whole number, not ~s"
           max-iterations))
  (unless (and (listp rules) (not (%improper-list-p rules)))
    (error "plan-transformationally: :rules must be a list of transformation rules, not ~s"
           rules))
  (dolist (r rules) (%known-rule r 'plan-transformationally))
  (unless (or (null stream) (eq stream t) (streamp stream))
    (error "plan-transformationally: :stream must be nil, t or a stream, not ~s" stream)))

;;; What became of one candidate of the plan CURRENT evaluated: the report's entry, and the
;;; candidate's evaluation when it was projected.
(defun %try-candidate (planning current candidate)
  (let ((entry (list :rule (getf candidate :rule) :flaw (getf candidate :flaw))))
    (cond
      ((not (eq (getf candidate :status) :applied))
       (values (list* :status (getf candidate :status) :reason (getf candidate :reason) entry)
               nil))
      ((%adds-nothing-p (getf current :replacements) (getf candidate :replacements))
       (values (list* :status :no-change :reason "the plan already has this code" entry) nil))
      (t
       (let* ((new (mapcar (lambda (r)
                             (list* :rule (getf candidate :rule)
                                    :flaw (getf (getf candidate :flaw) :class) r))
                           (getf candidate :replacements)))
              (evaluation (%evaluate planning
                                     (%merge-replacements (getf current :replacements) new))))
         (multiple-value-bind (verdict reason) (%candidate-verdict candidate current evaluation)
           (values (append (list :status verdict :reason reason)
                           (unless (eq verdict :timed-out)
                             (list :after (%evaluation-summary evaluation)))
                           entry)
                   evaluation)))))))

(defun %print-candidate (stream entry)
  (let ((after (getf entry :after)))
    (%say stream "  rule ~a on ~a: ~a~@[: ~a~]~%" (getf entry :rule)
          (%describe-flaw (getf entry :flaw))
          (if (eq (getf entry :status) :improves)
              (format nil "mean ~,2f s, success ~a%" (getf after :mean-duration)
                      (%percent (getf after :success-rate)))
              (string-downcase (symbol-name (getf entry :status))))
          (cond ((eq (getf entry :status) :improves) nil)
                (after (format nil "~a (mean ~,2f s, success ~a%)" (getf entry :reason)
                               (getf after :mean-duration) (%percent (getf after :success-rate))))
                (t (getf entry :reason))))))

;;; Iteration K from the plan CURRENT evaluated: every candidate its runs gave is tried (until
;;; the time runs out), the fastest improving one wins. Returns the iteration's report entry,
;;; the winner's evaluation (nil when none), and whether the time ran out.
(defun %planning-iteration (planning k current)
  (let ((stream (%planning-stream planning)) (tried nil) (best nil) (best-entry nil)
        (timed-out nil))
    (%say stream "iteration ~d~%" k)
    (dolist (flaw (getf current :flaws))
      (%say stream "  flaw ~a (~{~a~^ < ~})~%" (%describe-flaw flaw) (rest (getf flaw :classes))))
    (unless (getf current :candidates) (%say stream "  no rule fixes these flaws~%"))
    (dolist (candidate (getf current :candidates))
      (if timed-out
          (let ((entry (list :status :not-tried :rule (getf candidate :rule)
                             :flaw (getf candidate :flaw))))
            (%print-candidate stream entry)
            (push entry tried))
          (multiple-value-bind (entry evaluation) (%try-candidate planning current candidate)
            (when (eq (getf entry :status) :timed-out) (setq timed-out t))
            (when (and (eq (getf entry :status) :improves)
                       (or (null best)
                           (< (getf evaluation :mean-duration) (getf best :mean-duration))))
              (setq best evaluation best-entry entry))
            (%print-candidate stream entry)
            (push entry tried))))
    (when best-entry (setf (getf best-entry :status) :accepted))
    (when best
      (%say stream "  applied ~a: mean ~,2f s -> ~,2f s, success ~a% -> ~a%~%"
            (getf best-entry :rule) (getf current :mean-duration) (getf best :mean-duration)
            (%percent (getf current :success-rate)) (%percent (getf best :success-rate))))
    (values (list :iteration k :before (%evaluation-summary current) :flaws (getf current :flaws)
                  :candidates (nreverse tried) :applied (and best-entry (getf best-entry :rule)))
            best timed-out)))

(defun %print-planning-end (stream stopped original current projections seconds)
  (%say stream "stopped: ~a~%" (%stop-reason stopped))
  (let ((warned (+ (%warning-count (getf original :runs))
                   (if (eq current original) 0 (%warning-count (getf current :runs))))))
    (when (> warned 0)
      (%say stream "~d projection~:p of the original and the best plan wrote warnings (ARPLACE extrapolating, say); the report keeps them~%"
            warned)))
  (%say stream "best: mean ~,2f s (~,2f s before), success ~a% (~a% before); ~d projection~:p in ~,2f s~%"
        (getf current :mean-duration) (getf original :mean-duration)
        (%percent (getf current :success-rate)) (%percent (getf original :success-rate))
        projections seconds))

(defun plan-transformationally (plan &key (seeds 10) (timeout 60) (max-iterations 10) rules
                                          stream)
  "Improves the top-level plan PLAN by transformational planning: projects it under seeds 1 to
SEEDS, finds its behaviour flaws, applies the rules (RULES, default all) that fix them, projects
each candidate under the same seeds, and keeps the fastest one that is faster on average and
succeeds at least as often. Stops when no flaw is left, no rule helps, MAX-ITERATIONS are done
or TIMEOUT seconds of real time have passed, and leaves the best plan's replacements in place.
Prints each iteration on STREAM when given. Returns the report, a plist (see the README)."
  (%check-planning-arguments plan seeds timeout max-iterations rules stream)
  (let* ((started (%planner-seconds))
         (planning (make-%planning :plan plan :base (%code-replacements) :seeds seeds
                                   :rules (or rules (transformation-rules))
                                   :deadline (+ started timeout) :stream stream))
         (saved-seed (projection-seed))
         (original nil) (current nil) (iterations nil) (stopped nil))
    (unwind-protect
         (progn
           (setq original (%evaluate planning nil) current original)
           (%say stream "~a, ~:[~d of ~d seeds before the time ran out~;~*~d seed~:p~]: mean ~,2f s, success ~a%~%"
                 plan (getf current :complete) (length (getf current :runs)) seeds
                 (getf current :mean-duration) (%percent (getf current :success-rate)))
           (when (getf current :error)
             (error "plan-transformationally: ~a cannot run (seed ~a): ~a" plan
                    (getf (getf current :error) :seed) (getf (getf current :error) :message)))
           (unless (getf current :complete) (setq stopped :timeout))
           (do ((k 1 (+ k 1))) (stopped)
             (cond ((null (getf current :flaws)) (setq stopped :no-flaws))
                   ((> k max-iterations) (setq stopped :max-iterations))
                   (t (multiple-value-bind (iteration best timed-out)
                          (%planning-iteration planning k current)
                        (push iteration iterations)
                        (when best (setq current best))
                        (cond (timed-out (setq stopped :timeout))
                              ((null best) (setq stopped :no-improvement))))))))
      (projection-seed saved-seed)
      (%set-code-replacements (%planning-base planning))
      (when current (install-replacements (getf current :replacements))))
    (let ((seconds (- (%planner-seconds) started)))
      (%print-planning-end stream stopped original current (%planning-projections planning)
                           seconds)
      (list :plan plan :seeds seeds :stopped stopped
            :original (%evaluation-summary original)
            :best (%evaluation-summary current)
            :replacements (getf current :replacements)
            :iterations (nreverse iterations)
            :projections (%planning-projections planning)
            :seconds seconds))))

(defun %stop-reason (stopped)
  (case stopped
    (:no-flaws "no behaviour flaw is left")
    (:no-improvement "no rule improves the plan")
    (:max-iterations "the iterations ran out")
    (:timeout "the time ran out")
    (t (format nil "~a" stopped))))
