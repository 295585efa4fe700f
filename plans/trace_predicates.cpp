// The trace predicates. Each call answers from an index of the current trace: events grouped
// by task, fluent, object and kind, so a call with its task bound reads only that task's
// events. The index is an immutable snapshot shared with the answers drawn from it; a trace
// that grew gets a new snapshot extended by its new events, and lazy answers still pending
// keep reading the old one.
#include "plans/trace_predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "reasoning/prolog/native_predicates.hpp"
#include "runtime/printer.hpp"
#include "runtime/reader.hpp"

namespace arplan::plans {
namespace {

using prolog::Answers;
using prolog::PredicateCall;

// --- event fields; a missing or mistyped field (a hand-built trace) counts as absent

const TraceValue* field(const TraceEvent& e, const char* key) {
  auto it = e.fields.find(key);
  return it == e.fields.end() ? nullptr : &it->second;
}

template <class T>
const T* field_as(const TraceEvent& e, const char* key) {
  const TraceValue* v = field(e, key);
  return v ? std::get_if<T>(v) : nullptr;
}

std::optional<int64_t> id_field(const TraceEvent& e, const char* key) {
  const int64_t* id = field_as<int64_t>(e, key);
  return id ? std::optional(*id) : std::nullopt;
}

bool is_terminal(const std::string& status) {
  return status == "succeeded" || status == "failed" || status == "evaporated";
}

// --- Lisp data made from fields, fresh for each answer (Values must not outlive one)

Value sexp(Ctx& cx, const std::string& text) { return read_from_string(cx, text, 0, nullptr); }

Value floats(Ctx& cx, const std::vector<double>& xs) {
  Value list = Value::nil();
  for (size_t i = xs.size(); i-- > 0;) list = cx.rt.cons(cx.rt.make_float(xs[i]), list);
  return list;
}

// The printed form a sexp field reads back as, so that "(at  cup)" and "(at cup)" are one key.
std::string canonical(Ctx& cx, const std::string& text) {
  return print_to_string(cx, sexp(cx, text));
}

// Query arguments come from the engine with unbound variables as uninterned ?_G symbols.
bool is_variable(Value v) {
  return v.is(Type::Symbol) && !(v.as<Symbol>()->flags & Symbol::kInterned) &&
         symbol_name(v).starts_with('?');
}

bool is_ground(Ctx& cx, Value v) {
  cx.check_c_stack();
  for (; v.is_cons(); v = cdr(v))
    if (!is_ground(cx, car(v))) return false;
  return !is_variable(v);
}

bool is_named(Value v, std::string_view name) {
  return v.is(Type::Symbol) && symbol_name(v) == name;
}

// --- the index

struct TaskEntry {
  int64_t id = 0;
  size_t created = 0;  // its task-created event
  std::optional<int64_t> parent;
  std::vector<int64_t> children;
  std::vector<size_t> statuses, goals, locations;  // its events of those kinds, in order
};

// Events of one key (a fluent's name, an object), the key first seen first.
struct EventGroups {
  std::vector<std::vector<size_t>> groups;
  std::unordered_map<std::string, size_t> by_key;
  void add(std::string key, size_t event) {
    auto [it, fresh] = by_key.emplace(std::move(key), groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(event);
  }
};

// Where a task's own events of this kind are kept, if it is one of those kinds.
std::vector<size_t> TaskEntry::*task_event_list(const std::string& kind) {
  if (kind == "task-status") return &TaskEntry::statuses;
  if (kind == "goal") return &TaskEntry::goals;
  if (kind == "at-location") return &TaskEntry::locations;
  return nullptr;
}

struct TraceIndex {
  const Trace* trace = nullptr;
  size_t event_count = 0;
  TraceEvent last_event;  // tells a grown trace from another one under the same pointer
  double end_time = 0;
  std::vector<TaskEntry> tasks;  // in creation order
  std::unordered_map<int64_t, size_t> task_at;
  std::vector<size_t> goals, designators, beliefs, world;  // every event of the kind
  std::unordered_map<int64_t, std::vector<size_t>> designator_events;
  std::unordered_map<std::string, std::vector<size_t>> world_by_event;
  EventGroups fluents, beliefs_by_object;

  const TraceEvent& event(size_t i) const { return trace->events[i]; }
  const TaskEntry* task(std::optional<int64_t> id) const {
    if (!id) return nullptr;
    auto it = task_at.find(*id);
    return it == task_at.end() ? nullptr : &tasks[it->second];
  }
  TaskEntry* task(std::optional<int64_t> id) {
    return const_cast<TaskEntry*>(std::as_const(*this).task(id));
  }
  const TaskEntry* parent(const TaskEntry& t) const { return task(t.parent); }
  const TraceEvent* outcome(const TaskEntry& t) const {
    if (t.statuses.empty()) return nullptr;
    const TraceEvent& last = event(t.statuses.back());
    const std::string* status = field_as<std::string>(last, "status");
    return status && is_terminal(*status) ? &last : nullptr;
  }

  void add_events_from(Ctx& cx, size_t first);
};

void TraceIndex::add_events_from(Ctx& cx, size_t first) {
  for (size_t i = first; i < trace->events.size(); ++i) {
    const TraceEvent& e = event(i);
    end_time = std::max(end_time, e.time);
    if (e.kind == "task-created") {
      std::optional<int64_t> id = id_field(e, "task");
      if (!id || task_at.count(*id)) continue;
      TaskEntry entry;
      entry.id = *id;
      entry.created = i;
      entry.parent = id_field(e, "parent");
      if (TaskEntry* parent = task(entry.parent)) parent->children.push_back(*id);
      task_at.emplace(*id, tasks.size());
      tasks.push_back(std::move(entry));
    } else if (auto own_events = task_event_list(e.kind)) {
      TaskEntry* t = task(id_field(e, "task"));
      if (!t) continue;
      (t->*own_events).push_back(i);
      if (e.kind == "goal") goals.push_back(i);
    } else if (e.kind == "designator") {
      if (std::optional<int64_t> id = id_field(e, "designator")) {
        designators.push_back(i);
        designator_events[*id].push_back(i);
      }
    } else if (e.kind == "fluent") {
      if (const std::string* name = field_as<std::string>(e, "name"))
        fluents.add(canonical(cx, *name), i);
    } else if (e.kind == "belief") {
      if (const std::string* object = field_as<std::string>(e, "object")) {
        beliefs.push_back(i);
        beliefs_by_object.add(canonical(cx, *object), i);
      }
    } else if (e.kind == "world") {
      if (const std::string* kind = field_as<std::string>(e, "event")) {
        world.push_back(i);
        world_by_event[*kind].push_back(i);
      }
    }
  }
  event_count = trace->events.size();
  if (event_count) last_event = trace->events.back();
}

using IndexPtr = std::shared_ptr<const TraceIndex>;

class TraceIndexCache {
 public:
  explicit TraceIndexCache(std::function<const Trace*()> current) : current_(std::move(current)) {}

  // The index of the current trace, or null when there is none.
  IndexPtr current(Ctx& cx) {
    const Trace* trace = current_();
    if (!trace) return nullptr;
    size_t n = trace->events.size();
    bool extends =
        index_ && index_->trace == trace && index_->event_count <= n &&
        (index_->event_count == 0 || trace->events[index_->event_count - 1] == index_->last_event);
    if (extends && index_->event_count == n) return index_;
    auto next = extends ? std::make_shared<TraceIndex>(*index_) : std::make_shared<TraceIndex>();
    next->trace = trace;
    next->add_events_from(cx, next->event_count);
    index_ = std::move(next);
    return index_;
  }

 private:
  std::function<const Trace*()> current_;
  IndexPtr index_;
};

// --- answer generators

// Answers from `items`, each tried in turn by try_answer(call, index, item). The answers hold
// the index snapshot they read.
template <class Item, class TryAnswer>
Answers each(IndexPtr index, std::vector<Item> items, TryAnswer try_answer) {
  if (items.empty()) return nullptr;
  return [index = std::move(index), items = std::move(items), try_answer,
          next = size_t{0}](PredicateCall& c) mutable {
    while (next < items.size())
      if (try_answer(c, *index, items[next++])) return true;
    return false;
  };
}

using TaskPair = std::pair<int64_t, int64_t>;

Answers each_pair(IndexPtr index, std::vector<TaskPair> pairs) {
  return each(std::move(index), std::move(pairs),
              [](PredicateCall& c, const TraceIndex&, const TaskPair& p) {
                return c.unify(0, Value::fixnum(p.first)) && c.unify(1, Value::fixnum(p.second));
              });
}

// What argument i says about a task: unbound, or bound to the task (null if it names none).
struct TaskArg {
  bool bound;
  const TaskEntry* task;
};

TaskArg task_arg(PredicateCall& c, int i, const TraceIndex& index) {
  if (!c.bound(i)) return {false, nullptr};
  Value v = c.arg(i);
  return {true, v.is_fixnum() ? index.task(v.as_fixnum()) : nullptr};
}

// Positions in index.tasks of the tasks argument i can be.
std::vector<size_t> task_candidates(PredicateCall& c, int i, const TraceIndex& index) {
  TaskArg t = task_arg(c, i, index);
  if (t.bound) {
    if (!t.task) return {};
    return {static_cast<size_t>(t.task - index.tasks.data())};
  }
  std::vector<size_t> all(index.tasks.size());
  for (size_t k = 0; k < all.size(); ++k) all[k] = k;
  return all;
}

// The events of a kind argument i allows: the named task's, or everyone's.
std::vector<size_t> task_events(PredicateCall& c, int i, const TraceIndex& index,
                                std::vector<size_t> TaskEntry::*of_task,
                                const std::vector<size_t>& all) {
  TaskArg t = task_arg(c, i, index);
  if (!t.bound) return all;
  return t.task ? (*t.task).*of_task : std::vector<size_t>{};
}

using Opener = std::function<Answers(PredicateCall&, IndexPtr)>;

// (NAME ?task ?x): at most one ?x per task, which value_of(cx, index, task) gives or not.
template <class ValueOf>
Opener per_task(ValueOf value_of) {
  return [value_of](PredicateCall& call, IndexPtr index) {
    std::vector<size_t> tasks = task_candidates(call, 0, *index);
    return each(std::move(index), std::move(tasks),
                [value_of](PredicateCall& c, const TraceIndex& idx, size_t pos) {
                  const TaskEntry& t = idx.tasks[pos];
                  std::optional<Value> v = value_of(c.cx(), idx, t);
                  return v && c.unify(0, Value::fixnum(t.id)) && c.unify(1, *v);
                });
  };
}

// A field of an event as Lisp data, or nothing when it is absent or null. Sexp fields are
// read; a field the recorder stored as a typed value (TraceRecorder::field) is that value.
std::optional<Value> lisp_field(Ctx& cx, const TraceEvent* e, const char* key) {
  const TraceValue* v = e ? field(*e, key) : nullptr;
  if (!v) return std::nullopt;
  return std::visit(
      [&](const auto& x) -> std::optional<Value> {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::nullptr_t>)
          return std::nullopt;
        else if constexpr (std::is_same_v<T, bool>)
          return x ? Value::object(cx.rt.sym.t) : Value::nil();
        else if constexpr (std::is_same_v<T, int64_t>)
          return cx.rt.make_integer(cx, x);
        else if constexpr (std::is_same_v<T, double>)
          return cx.rt.make_float(x);
        else if constexpr (std::is_same_v<T, std::string>)
          return sexp(cx, x);
        else
          return floats(cx, x);
      },
      *v);
}

std::optional<Value> time_of(Ctx& cx, const TraceEvent* e) {
  return e ? std::optional(cx.rt.make_float(e->time)) : std::nullopt;
}

// --- the task tree

Answers task(PredicateCall& call, IndexPtr index) {
  std::vector<size_t> tasks = task_candidates(call, 0, *index);
  return each(std::move(index), std::move(tasks),
              [](PredicateCall& c, const TraceIndex& idx, size_t pos) {
                return c.unify(0, Value::fixnum(idx.tasks[pos].id));
              });
}

Opener created_sexp(const char* key) {
  return per_task([key](Ctx& cx, const TraceIndex& idx, const TaskEntry& t) {
    return lisp_field(cx, &idx.event(t.created), key);
  });
}

Answers subtask(PredicateCall& call, IndexPtr index) {
  TaskArg parent = task_arg(call, 0, *index), child = task_arg(call, 1, *index);
  std::vector<TaskPair> pairs;
  if (child.bound) {
    if (child.task && child.task->parent) pairs.emplace_back(*child.task->parent, child.task->id);
  } else if (parent.bound) {
    if (parent.task)
      for (int64_t c : parent.task->children) pairs.emplace_back(parent.task->id, c);
  } else {
    for (const TaskEntry& t : index->tasks)
      if (t.parent) pairs.emplace_back(*t.parent, t.id);
  }
  return each_pair(std::move(index), std::move(pairs));
}

// The ancestors of t, nearest first; bounded by the task count in case of a cyclic trace.
std::vector<int64_t> ancestors(const TraceIndex& index, const TaskEntry& t) {
  std::vector<int64_t> out;
  for (const TaskEntry* p = index.parent(t); p && out.size() < index.tasks.size();
       p = index.parent(*p))
    out.push_back(p->id);
  return out;
}

Answers subtask_plus(PredicateCall& call, IndexPtr index) {
  TaskArg ancestor = task_arg(call, 0, *index), descendant = task_arg(call, 1, *index);
  std::vector<TaskPair> pairs;
  if (descendant.bound) {
    if (descendant.task)
      for (int64_t a : ancestors(*index, *descendant.task))
        pairs.emplace_back(a, descendant.task->id);
  } else if (ancestor.bound) {
    // Depth first, children in creation order; visited tasks are skipped (a cyclic trace).
    if (!ancestor.task) return nullptr;
    std::vector<int64_t> stack(ancestor.task->children.rbegin(), ancestor.task->children.rend());
    std::unordered_set<int64_t> seen;
    while (!stack.empty()) {
      int64_t id = stack.back();
      stack.pop_back();
      if (!seen.insert(id).second) continue;
      pairs.emplace_back(ancestor.task->id, id);
      if (const TaskEntry* t = index->task(id))
        stack.insert(stack.end(), t->children.rbegin(), t->children.rend());
    }
  } else {
    for (const TaskEntry& t : index->tasks)
      for (int64_t a : ancestors(*index, t)) pairs.emplace_back(a, t.id);
  }
  return each_pair(std::move(index), std::move(pairs));
}

Answers task_sibling(PredicateCall& call, IndexPtr index) {
  TaskArg first = task_arg(call, 0, *index), second = task_arg(call, 1, *index);
  std::vector<TaskPair> pairs;
  auto add_siblings_of = [&](const TaskEntry& t, bool t_first) {
    const TaskEntry* parent = index->parent(t);
    if (!parent) return;
    for (int64_t s : parent->children)
      if (s != t.id) pairs.push_back(t_first ? TaskPair{t.id, s} : TaskPair{s, t.id});
  };
  if (first.bound || second.bound) {
    const TaskArg& pivot = first.bound ? first : second;
    if (pivot.task) add_siblings_of(*pivot.task, first.bound);
  } else {
    for (const TaskEntry& t : index->tasks) add_siblings_of(t, true);
  }
  return each_pair(std::move(index), std::move(pairs));
}

// --- goals and outcomes

// (NAME ?task ?x) over the task's goal events, ?x being the sexp field `key`.
Opener goal_field(const char* key) {
  return [key](PredicateCall& call, IndexPtr index) {
    std::vector<size_t> goals = task_events(call, 0, *index, &TaskEntry::goals, index->goals);
    return each(std::move(index), std::move(goals),
                [key](PredicateCall& c, const TraceIndex& idx, size_t i) {
                  const TraceEvent& e = idx.event(i);
                  std::optional<int64_t> t = id_field(e, "task");
                  std::optional<Value> v = lisp_field(c.cx(), &e, key);
                  return t && v && c.unify(0, Value::fixnum(*t)) && c.unify(1, *v);
                });
  };
}

std::optional<Value> status_keyword(Ctx& cx, const TraceEvent* e) {
  const std::string* status = e ? field_as<std::string>(*e, "status") : nullptr;
  return status ? std::optional(cx.rt.keyword(*status)) : std::nullopt;
}

const TraceEvent* last_status(const TraceIndex& idx, const TaskEntry& t) {
  return t.statuses.empty() ? nullptr : &idx.event(t.statuses.back());
}

const TraceEvent* first_running(const TraceIndex& idx, const TaskEntry& t) {
  for (size_t i : t.statuses) {
    const std::string* status = field_as<std::string>(idx.event(i), "status");
    if (status && *status == "running") return &idx.event(i);
  }
  return nullptr;
}

// Only a task that succeeded has a result; a null one is nil.
std::optional<Value> task_result(Ctx& cx, const TraceIndex& idx, const TaskEntry& t) {
  const TraceEvent* outcome = idx.outcome(t);
  const std::string* status = outcome ? field_as<std::string>(*outcome, "status") : nullptr;
  if (!status || *status != "succeeded") return std::nullopt;
  return lisp_field(cx, outcome, "result").value_or(Value::nil());
}

// (TYPE "message"); a failure recorded without a type (null or nil) is a plain error.
std::optional<Value> task_error(Ctx& cx, const TraceIndex& idx, const TaskEntry& t) {
  const TraceEvent* outcome = idx.outcome(t);
  const std::string* message = outcome ? field_as<std::string>(*outcome, "error") : nullptr;
  if (!message) return std::nullopt;
  Value type = lisp_field(cx, outcome, "error-type").value_or(Value::nil());
  if (type.is_nil()) type = Value::object(cx.rt.sym.error);
  return cx.rt.list({type, cx.rt.make_string(*message)});
}

// --- holds: what held when

// A span over which one fluent value or task status held: [start, end), begun by `event`.
struct Span {
  double start, end;
  size_t event;
};

// The spans of one timeline (its changes in order, `key` the changing field). A change
// overridden at its own instant never held; consecutive equal values are one span.
std::vector<Span> spans_of(const TraceIndex& idx, const std::vector<size_t>& changes,
                           const char* key) {
  std::vector<Span> spans;
  for (size_t k = 0; k < changes.size(); ++k) {
    const TraceEvent& e = idx.event(changes[k]);
    const TraceValue* value = field(e, key);
    if (!value) continue;
    double end = k + 1 < changes.size() ? idx.event(changes[k + 1]).time
                                        : std::numeric_limits<double>::infinity();
    if (end <= e.time) continue;
    if (!spans.empty() && *field(idx.event(spans.back().event), key) == *value) {
      spans.back().end = end;
      continue;
    }
    spans.push_back({e.time, end, changes[k]});
  }
  return spans;
}

// A time term decoded: (at T), (during A B) or (throughout A B), each instant given or not.
struct TimeTerm {
  enum Kind { At, During, Throughout } kind = At;
  std::optional<double> from, to;
  bool instants_given() const { return from && (kind == At || to); }
};

std::optional<std::optional<double>> instant(Value v) {
  if (v.is_fixnum()) return static_cast<double>(v.as_fixnum());
  if (v.is(Type::Float)) return v.as<Float>()->value;
  if (is_variable(v)) return std::optional<double>();
  return std::nullopt;  // neither a number nor a variable: no instant matches
}

std::optional<TimeTerm> decode_time_term(Ctx& cx, Value v) {
  if (is_variable(v)) return TimeTerm{};
  if (!v.is_cons()) return std::nullopt;
  TimeTerm term;
  size_t arity = list_length(cx, v) - 1;
  if (is_named(car(v), "at") && arity == 1) {
    term.kind = TimeTerm::At;
  } else if ((is_named(car(v), "during") || is_named(car(v), "throughout")) && arity == 2) {
    term.kind = is_named(car(v), "during") ? TimeTerm::During : TimeTerm::Throughout;
    auto to = instant(car(cdr(cdr(v))));
    if (!to) return std::nullopt;
    term.to = *to;
  } else {
    return std::nullopt;
  }
  auto from = instant(car(cdr(v)));
  if (!from) return std::nullopt;
  term.from = *from;
  return term;
}

bool span_matches(const Span& s, const TimeTerm& term) {
  if (!term.instants_given()) return true;  // enumerating: every span answers
  double a = *term.from;
  switch (term.kind) {
    case TimeTerm::At:
      return s.start <= a && a < s.end;
    case TimeTerm::During:
      return a <= *term.to && s.start <= *term.to && s.end > a;
    case TimeTerm::Throughout:
      return a <= *term.to && s.start <= a && s.end > *term.to;
  }
  return false;
}

// The time term a span answers with when the query left instants open: its start, and for
// during/throughout its end (the next change, or the trace's end for the last span).
Value span_time_term(Ctx& cx, const TraceIndex& idx, const Span& s, TimeTerm::Kind kind) {
  Runtime& rt = cx.rt;
  Value start = rt.make_float(s.start);
  if (kind == TimeTerm::At) return rt.list({Value::object(rt.intern("at")), start});
  double end = std::isinf(s.end) ? std::max(idx.end_time, s.start) : s.end;
  const char* name = kind == TimeTerm::During ? "during" : "throughout";
  return rt.list({Value::object(rt.intern(name)), start, rt.make_float(end)});
}

struct HeldFact {
  bool is_fluent;
  size_t timeline;  // a fluent group, or a task's position
  Span span;
};

Answers holds(PredicateCall& call, IndexPtr index) {
  Ctx& cx = call.cx();
  std::optional<TimeTerm> term = decode_time_term(cx, call.arg(1));
  if (!term) return nullptr;
  Value fact = call.arg(0);
  bool any_fact = is_variable(fact);
  bool fluents = any_fact || (is_named(car(fact), "fluent-value") && list_length(cx, fact) == 3);
  bool statuses = any_fact || (is_named(car(fact), "task-status") && list_length(cx, fact) == 3);

  std::vector<HeldFact> held;
  auto add_timeline = [&](bool is_fluent, size_t timeline, const std::vector<size_t>& changes) {
    for (const Span& s : spans_of(*index, changes, is_fluent ? "value" : "status"))
      if (span_matches(s, *term)) held.push_back({is_fluent, timeline, s});
  };
  Value named = car(cdr(fact));  // the fluent's name or the task, unless the fact is a variable
  if (fluents) {
    const EventGroups& groups = index->fluents;
    if (!any_fact && is_ground(cx, named)) {
      auto it = groups.by_key.find(print_to_string(cx, named));
      if (it != groups.by_key.end()) add_timeline(true, it->second, groups.groups[it->second]);
    } else {
      for (size_t g = 0; g < groups.groups.size(); ++g) add_timeline(true, g, groups.groups[g]);
    }
  }
  if (statuses) {
    if (!any_fact && named.is_fixnum()) {
      if (const TaskEntry* t = index->task(named.as_fixnum()))
        add_timeline(false, static_cast<size_t>(t - index->tasks.data()), t->statuses);
    } else if (any_fact || is_variable(named)) {
      for (size_t p = 0; p < index->tasks.size(); ++p)
        add_timeline(false, p, index->tasks[p].statuses);
    }
  }
  return each(std::move(index), std::move(held),
              [kind = term->kind, bind_time = !term->instants_given()](
                  PredicateCall& c, const TraceIndex& idx, const HeldFact& h) {
                Ctx& cx = c.cx();
                Runtime& rt = cx.rt;
                const TraceEvent& change = idx.event(h.span.event);
                Value held_fact;
                if (h.is_fluent) {
                  held_fact = rt.list({Value::object(rt.intern("fluent-value")),
                                       *lisp_field(cx, &change, "name"),
                                       lisp_field(cx, &change, "value").value_or(Value::nil())});
                } else {
                  held_fact = rt.list({Value::object(rt.intern("task-status")),
                                       Value::fixnum(idx.tasks[h.timeline].id),
                                       *status_keyword(cx, &change)});
                }
                if (!c.unify(0, held_fact)) return false;
                return !bind_time || c.unify(1, span_time_term(cx, idx, h.span, kind));
              });
}

// --- occurs: world events

// Each world event as a term: its kind, then these fields (strings as symbols, "" as nil;
// arrays as lists of floats).
struct WorldEventShape {
  std::string_view event;
  std::vector<const char*> fields;
};
const std::vector<WorldEventShape>& world_event_shapes() {
  static const std::vector<WorldEventShape> shapes = {
      {"location-changed", {"subject", "pose"}},
      {"navigation-failed", {"reason"}},
      {"collision", {"subject", "other"}},
      {"object-perceived", {"subject", "position"}},
      {"grasp-succeeded", {"subject", "other"}},
      {"grasp-failed", {"subject", "other", "reason"}},
      {"object-lifted", {"subject"}},
      {"object-put-down", {"subject", "position"}},
      {"action-interrupted", {"subject", "other"}},
  };
  return shapes;
}

std::optional<Value> world_event_term(Ctx& cx, const TraceEvent& e) {
  const std::string* kind = field_as<std::string>(e, "event");
  const auto& shapes = world_event_shapes();
  auto shape = std::find_if(shapes.begin(), shapes.end(),
                            [&](const WorldEventShape& s) { return kind && s.event == *kind; });
  if (shape == shapes.end()) return std::nullopt;
  std::vector<Value> items{Value::object(cx.rt.intern(*kind))};
  for (const char* key : shape->fields) {
    if (const std::string* s = field_as<std::string>(e, key)) {
      items.push_back(s->empty() ? Value::nil() : Value::object(cx.rt.intern(*s)));
    } else if (const std::vector<double>* xs = field_as<std::vector<double>>(e, key)) {
      items.push_back(floats(cx, *xs));
    } else {
      return std::nullopt;
    }
  }
  return vector_to_list(cx.rt, items.data(), items.size());
}

Answers occurs(PredicateCall& call, IndexPtr index) {
  std::vector<size_t> events = index->world;
  if (call.bound(0)) {
    Value head = car(call.arg(0));
    auto it = head.is(Type::Symbol) ? index->world_by_event.find(std::string(symbol_name(head)))
                                    : index->world_by_event.end();
    events = it == index->world_by_event.end() ? std::vector<size_t>{} : it->second;
  }
  return each(std::move(index), std::move(events),
              [](PredicateCall& c, const TraceIndex& idx, size_t i) {
                const TraceEvent& e = idx.event(i);
                std::optional<Value> term = world_event_term(c.cx(), e);
                return term && c.unify(0, *term) && c.unify(1, c.cx().rt.make_float(e.time));
              });
}

// (object-truth ?object ?position ?time): where an object really was at a world event that
// knows it: a projection's grasps record the grasped object's true position ("truth").
Answers object_truth(PredicateCall& call, IndexPtr index) {
  std::vector<size_t> events;
  const bool named = call.bound(0) && call.arg(0).is(Type::Symbol);
  for (size_t i : index->world) {
    const TraceEvent& e = index->event(i);
    const std::string* subject = field_as<std::string>(e, "subject");
    if (!subject || subject->empty() || !field_as<std::vector<double>>(e, "truth")) continue;
    if (named && symbol_name(call.arg(0)) != *subject) continue;
    events.push_back(i);
  }
  return each(
      std::move(index), std::move(events), [](PredicateCall& c, const TraceIndex& idx, size_t i) {
        Ctx& cx = c.cx();
        const TraceEvent& e = idx.event(i);
        return c.unify(0, Value::object(cx.rt.intern(*field_as<std::string>(e, "subject")))) &&
               c.unify(1, floats(cx, *field_as<std::vector<double>>(e, "truth"))) &&
               c.unify(2, cx.rt.make_float(e.time));
      });
}

// --- locations, beliefs, designators

// Where a task ran: the last at-location event of the task or of its closest ancestor that
// has one; failing that, that of the one at-location inside it, when there is exactly one (a
// goal such as entity-picked-up runs its actions in an at-location child). A task whose
// subtasks ran at several places has no single location.
const TraceEvent* task_location_event(const TraceIndex& idx, const TaskEntry& t) {
  const TaskEntry* at = &t;
  for (size_t steps = 0; at && steps <= idx.tasks.size(); ++steps, at = idx.parent(*at))
    if (!at->locations.empty()) return &idx.event(at->locations.back());
  const TaskEntry* inner = nullptr;
  std::vector<int64_t> pending(t.children.begin(), t.children.end());
  for (size_t visited = 0; !pending.empty() && visited <= idx.tasks.size(); ++visited) {
    const TaskEntry* d = idx.task(pending.back());
    pending.pop_back();
    if (!d) continue;
    if (d->locations.empty()) {
      pending.insert(pending.end(), d->children.begin(), d->children.end());
    } else if (inner) {
      return nullptr;
    } else {
      inner = d;
    }
  }
  return inner ? &idx.event(inner->locations.back()) : nullptr;
}

std::optional<Value> task_location(Ctx& cx, const TraceIndex& idx, const TaskEntry& t) {
  const TraceEvent* e = task_location_event(idx, t);
  const std::vector<double>* pose = e ? field_as<std::vector<double>>(*e, "reached") : nullptr;
  return pose ? std::optional(floats(cx, *pose)) : std::nullopt;
}

std::optional<Value> task_location_designator(Ctx&, const TraceIndex& idx, const TaskEntry& t) {
  const TraceEvent* e = task_location_event(idx, t);
  std::optional<int64_t> id = e ? id_field(*e, "designator") : std::nullopt;
  return id ? std::optional(Value::fixnum(*id)) : std::nullopt;
}

// The belief events argument 0 allows: the named object's, or every object's.
std::vector<size_t> belief_candidates(PredicateCall& call, const TraceIndex& index,
                                      bool latest_only) {
  const EventGroups& objects = index.beliefs_by_object;
  Value object = call.arg(0);
  if (is_ground(call.cx(), object)) {
    auto it = objects.by_key.find(print_to_string(call.cx(), object));
    if (it == objects.by_key.end()) return {};
    const std::vector<size_t>& events = objects.groups[it->second];
    return latest_only ? std::vector<size_t>{events.back()} : events;
  }
  if (!latest_only) return index.beliefs;
  std::vector<size_t> latest;
  for (const std::vector<size_t>& events : objects.groups) latest.push_back(events.back());
  return latest;
}

Opener belief(bool latest_only) {
  return [latest_only](PredicateCall& call, IndexPtr index) {
    std::vector<size_t> events = belief_candidates(call, *index, latest_only);
    return each(std::move(index), std::move(events),
                [latest_only](PredicateCall& c, const TraceIndex& idx, size_t i) {
                  Ctx& cx = c.cx();
                  const TraceEvent& e = idx.event(i);
                  const auto* position = field_as<std::vector<double>>(e, "position");
                  const auto* covariance = field_as<std::vector<double>>(e, "covariance");
                  if (!position || !covariance) return false;
                  return c.unify(0, *lisp_field(cx, &e, "object")) &&
                         c.unify(1, floats(cx, *position)) && c.unify(2, floats(cx, *covariance)) &&
                         (latest_only || c.unify(3, cx.rt.make_float(e.time)));
                });
  };
}

Answers designator_solution(PredicateCall& call, IndexPtr index) {
  std::vector<size_t> events = index->designators;
  if (call.bound(0)) {
    Value id = call.arg(0);
    auto it = id.is_fixnum() ? index->designator_events.find(id.as_fixnum())
                             : index->designator_events.end();
    events = it == index->designator_events.end() ? std::vector<size_t>{} : it->second;
  }
  return each(
      std::move(index), std::move(events), [](PredicateCall& c, const TraceIndex& idx, size_t i) {
        Ctx& cx = c.cx();
        const TraceEvent& e = idx.event(i);
        const std::string* cls = field_as<std::string>(e, "class");
        std::optional<Value> description = lisp_field(cx, &e, "description");
        if (!cls || !description) return false;
        Value solution = lisp_field(cx, &e, "solution").value_or(Value::nil());
        return c.unify(0, Value::fixnum(*id_field(e, "designator"))) &&
               c.unify(1, cx.rt.keyword(*cls)) && c.unify(2, *description) && c.unify(3, solution);
      });
}

}  // namespace

void install_trace_predicates(Runtime& rt, std::function<const Trace*()> current_trace) {
  auto cache = std::make_shared<TraceIndexCache>(std::move(current_trace));
  auto define = [&](const char* name, int arity, Opener open) {
    prolog::define_native_predicate(rt, name, arity,
                                    [cache, open = std::move(open)](PredicateCall& c) -> Answers {
                                      IndexPtr index = cache->current(c.cx());
                                      return index ? open(c, std::move(index)) : nullptr;
                                    });
  };
  using Idx = const TraceIndex&;
  using Task = const TaskEntry&;

  define("task", 1, task);
  define("task-path", 2, created_sexp("path"));
  define("task-name", 2, created_sexp("name"));
  define("subtask", 2, subtask);
  define("subtask+", 2, subtask_plus);
  define("task-sibling", 2, task_sibling);

  define("task-goal", 2, goal_field("goal"));
  define("goal-object", 2, goal_field("object"));
  define("task-status", 2, per_task([](Ctx& cx, Idx idx, Task t) {
           return status_keyword(cx, last_status(idx, t));
         }));
  define("task-outcome", 2,
         per_task([](Ctx& cx, Idx idx, Task t) { return status_keyword(cx, idx.outcome(t)); }));
  define("task-result", 2, per_task(task_result));
  define("task-error", 2, per_task(task_error));

  define("task-created-at", 2,
         per_task([](Ctx& cx, Idx idx, Task t) { return time_of(cx, &idx.event(t.created)); }));
  define("task-started-at", 2,
         per_task([](Ctx& cx, Idx idx, Task t) { return time_of(cx, first_running(idx, t)); }));
  define("task-ended-at", 2,
         per_task([](Ctx& cx, Idx idx, Task t) { return time_of(cx, idx.outcome(t)); }));

  define("holds", 2, holds);
  define("occurs", 2, occurs);
  define("object-truth", 3, object_truth);

  define("task-location", 2, per_task(task_location));
  define("task-location-designator", 2, per_task(task_location_designator));
  define("belief", 3, belief(true));
  define("belief-at", 4, belief(false));
  define("designator-solution", 4, designator_solution);
}

}  // namespace arplan::plans
