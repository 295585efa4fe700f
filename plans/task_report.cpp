#include "plans/task_report.hpp"

#include <cstdio>
#include <map>

namespace arplan::plans {

namespace {

template <typename T>
const T* get(const TraceEvent& e, const char* key) {
  auto it = e.fields.find(key);
  return it == e.fields.end() ? nullptr : std::get_if<T>(&it->second);
}

std::string fixed(double t) {
  if (t < 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", t);
  return buf;
}

// A DOT string: quotes and backslashes escaped, newlines as DOT's \n.
std::string dot_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

const char* colour_of(const std::string& status) {
  if (status == "succeeded") return "palegreen";
  if (status == "failed") return "salmon";
  if (status == "evaporated") return "lightgrey";
  return "lightyellow";
}

}  // namespace

std::vector<TaskRow> task_rows(const Trace& trace) {
  std::vector<TaskRow> rows;
  std::map<int64_t, size_t> index;
  for (const TraceEvent& e : trace.events) {
    const int64_t* id = get<int64_t>(e, "task");
    if (!id) continue;
    if (e.kind == "task-created") {
      TaskRow row;
      row.id = *id;
      if (const int64_t* parent = get<int64_t>(e, "parent")) row.parent = *parent;
      if (const std::string* name = get<std::string>(e, "name")) row.name = *name;
      if (const std::string* path = get<std::string>(e, "path")) row.path = *path;
      row.created = e.time;
      row.status = "created";
      auto up = index.find(row.parent);
      row.depth = up == index.end() ? 0 : rows[up->second].depth + 1;
      index[row.id] = rows.size();
      rows.push_back(std::move(row));
    } else if (e.kind == "task-status") {
      auto it = index.find(*id);
      if (it == index.end()) continue;
      TaskRow& row = rows[it->second];
      if (const std::string* status = get<std::string>(e, "status")) row.status = *status;
      if (row.status == "running" && row.started < 0) row.started = e.time;
      if (row.status == "succeeded" || row.status == "failed" || row.status == "evaporated")
        row.ended = e.time;
      if (const std::string* error = get<std::string>(e, "error")) row.error = *error;
    }
  }
  return rows;
}

std::string format_task_table(const Trace& trace) {
  std::string out = "  id  status      start      end  task\n";
  char buf[96];
  for (const TaskRow& row : task_rows(trace)) {
    std::snprintf(buf, sizeof buf, "%4lld  %-10s %6s %8s  ", static_cast<long long>(row.id),
                  row.status.c_str(), fixed(row.started).c_str(), fixed(row.ended).c_str());
    out += buf;
    out += std::string(static_cast<size_t>(row.depth) * 2, ' ') + row.name;
    if (!row.error.empty()) out += "  -- " + row.error;
    out += '\n';
  }
  return out;
}

std::string task_tree_dot(const Trace& trace) {
  std::string out =
      "digraph task_tree {\n  rankdir=TB;\n  node [shape=box, style=\"rounded,filled\", "
      "fontname=\"Helvetica\", fontsize=10];\n";
  for (const TaskRow& row : task_rows(trace)) {
    const std::string label =
        row.name + "\n" + row.status + "  " + fixed(row.started) + "-" + fixed(row.ended) + " s";
    out += "  t" + std::to_string(row.id) + " [label=" + dot_quoted(label) +
           ", fillcolor=" + colour_of(row.status) + "];\n";
    if (row.parent)
      out += "  t" + std::to_string(row.parent) + " -> t" + std::to_string(row.id) + ";\n";
  }
  return out + "}\n";
}

double trace_duration(const Trace& trace) {
  return trace.events.empty() ? 0 : trace.events.back().time;
}

}  // namespace arplan::plans
