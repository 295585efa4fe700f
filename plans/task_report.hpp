// The task tree of a run as people read it: an indented table (rpl run, :tasks) and a Graphviz
// drawing (rpl run --dot). Both are made from the trace alone, so a saved trace shows the same.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plans/trace.hpp"

namespace arplan::plans {

struct TaskRow {
  int64_t id = 0, parent = 0;  // parent 0: the root
  int depth = 0;
  std::string name, path, status, error;
  double created = 0, started = -1, ended = -1;
};

// The tasks of `trace` in creation order.
std::vector<TaskRow> task_rows(const Trace& trace);

// One line per task, indented by depth: id, status, start, end, name, and a failure's message.
std::string format_task_table(const Trace& trace);

// A digraph of the tree, nodes coloured by outcome.
std::string task_tree_dot(const Trace& trace);

// The simulated time of the trace's last event.
double trace_duration(const Trace& trace);

}  // namespace arplan::plans
