// The Prolog predicates over an execution trace, in CRAM's names: the task tree (task,
// subtask+, task-path...), task outcomes, what held when (holds), world events (occurs),
// and the facts behaviour-flaw definitions use (task-location, belief, designator-solution).
//
// Tasks and designators are their integer ids; statuses and designator classes are keywords
// (:succeeded, :location); "sexp" fields come back as Lisp data; poses, positions and
// covariances as lists of floats; times as floats. Every predicate takes any argument
// pattern. They answer over whatever trace `current_trace()` returns when a query calls them
// (a live run's or a loaded file's); null means no trace, and then nothing is true.
//
//   (task ?t)  (task-path ?t ?path)  (task-name ?t ?name)
//   (subtask ?parent ?child)  (subtask+ ?ancestor ?descendant)  (task-sibling ?t ?s)
//   (task-goal ?t ?goal)  (task-status ?t ?s)  (task-outcome ?t ?o)  (task-result ?t ?r)
//   (task-error ?t (?type ?message))
//       task-status is the last status recorded, task-outcome a terminal one only
//       (:succeeded :failed :evaporated); a result exists only for a task that succeeded,
//       an error only for one that ended with one; task-started-at is the first :running.
//   (task-created-at ?t ?time)  (task-started-at ?t ?time)  (task-ended-at ?t ?time)
//   (holds FACT TIME)  FACT: (fluent-value ?name ?value) | (task-status ?t ?s)
//                      TIME: (at ?t) | (during ?a ?b) | (throughout ?a ?b)
//       (at T): the value in force at T, set by the last change at or before T;
//       (during A B): held at some instant of [A, B]; (throughout A B): at every instant.
//       Instants left unbound enumerate the spans over which the fact held: (at ?t) binds
//       each span's start; during/throughout bind its start and its end (the next change,
//       or the time of the trace's last event). A span of no length never held.
//   (occurs EVENT ?time)  EVENT: (location-changed ?subject ?pose) (navigation-failed ?reason)
//       (collision ?subject ?other) (object-perceived ?object ?position)
//       (grasp-succeeded ?object ?arm) (grasp-failed ?object ?arm ?reason)
//       (object-lifted ?object) (object-put-down ?object ?position)
//       (action-interrupted ?who ?object): robot or an arm, cut short by the plan
//   (task-location ?t ?pose)  (task-location-designator ?t ?designator)
//   (goal-object ?t ?object)  (belief ?object ?position ?covariance)
//   (belief-at ?object ?position ?covariance ?time)
//   (designator-solution ?designator ?class ?description ?solution)
//
// The trace must outlive the answers drawn from it. A trace that grows is indexed again on
// the next call; one replaced under the same pointer is noticed and indexed afresh.
#pragma once

#include <functional>

#include "plans/trace.hpp"

namespace arplan {
class Runtime;
}

namespace arplan::plans {

// Needs the Prolog engine installed first (arplan::install_prolog).
void install_trace_predicates(Runtime& rt, std::function<const Trace*()> current_trace);

}  // namespace arplan::plans
