// JSON Lines for execution traces. Parsing goes through nlohmann-json; writing is our own,
// because nlohmann prints floats shortest-round-trip and golden files need a fixed precision.
#include "plans/trace_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace arplan::plans {
namespace {

constexpr int64_t kSchemaVersion = 1;
constexpr const char* kVersionKey = "arplan-trace";

// --- writing

void write_float(std::string& out, double d) {
  char buf[400];  // fixed notation of the largest double is 309 digits plus the decimals
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::fixed, 6);
  out.append(buf, end);
}

void write_string(std::string& out, std::string_view s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

// False, writing nothing more, at a float JSON cannot hold (NaN, infinities).
bool write_value(std::string& out, const TraceValue& v) {
  return std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::nullptr_t>) {
          out += "null";
        } else if constexpr (std::is_same_v<T, bool>) {
          out += x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, int64_t>) {
          out += std::to_string(x);
        } else if constexpr (std::is_same_v<T, double>) {
          if (!std::isfinite(x)) return false;
          write_float(out, x);
        } else if constexpr (std::is_same_v<T, std::string>) {
          write_string(out, x);
        } else {
          out += '[';
          for (size_t i = 0; i < x.size(); ++i) {
            if (i) out += ", ";
            if (!std::isfinite(x[i])) return false;
            write_float(out, x[i]);
          }
          out += ']';
        }
        return true;
      },
      v);
}

using Fields = std::vector<std::pair<std::string_view, const TraceValue*>>;

// One JSON object on one line; `fields` must be sorted by key. `where()` names the object
// in the error, built only when there is one.
template <class Where>
void write_object(std::string& out, const Fields& fields, Where where) {
  out += '{';
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ", ";
    write_string(out, fields[i].first);
    out += ": ";
    if (!write_value(out, *fields[i].second))
      throw std::invalid_argument(where() + ": \"" + std::string(fields[i].first) +
                                  "\" holds a non-finite float, which JSON cannot hold");
  }
  out += "}\n";
}

// --- reading

// A JSON value as an error message quotes it: in full when short, cut short when long. A
// container holding containers is named, not printed: dump() recurses, and a file may nest
// arrays deeper than the C stack.
std::string quote(const nlohmann::json& j) {
  if (j.is_structured()) {
    for (const auto& x : j)
      if (x.is_structured()) return std::string("a nested JSON ") + j.type_name();
  }
  std::string s = j.dump();
  constexpr size_t kLongest = 80;
  return s.size() <= kLongest ? s : s.substr(0, kLongest - 3) + "...";
}

class LineReader {
 public:
  LineReader(const std::string& file, size_t line) : file_(file), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw TraceFileError(file_ + ":" + std::to_string(line_) + ": " + what);
  }

  nlohmann::json parse_object(std::string_view text) const {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      // e.what() is "[json.exception.parse_error.N] parse error at line L, column C: why".
      std::string what = e.what();
      size_t why = what.find(": ");
      throw TraceFileError(
          file_ + ":" + std::to_string(line_) + ":" + std::to_string(e.byte) +
          ": not JSON: " + (why == std::string::npos ? what : what.substr(why + 2)));
    } catch (const nlohmann::json::out_of_range& e) {
      // A number beyond a double: "[json.exception.out_of_range.406] number overflow ...".
      std::string what = e.what();
      size_t why = what.find("] ");
      fail(why == std::string::npos ? what : what.substr(why + 2));
    }
    if (!j.is_object()) fail("expected a JSON object, got " + std::string(j.type_name()));
    return j;
  }

  TraceValue field_value(const std::string& key, const nlohmann::json& j) const {
    switch (j.type()) {
      case nlohmann::json::value_t::null:
        return nullptr;
      case nlohmann::json::value_t::boolean:
        return j.get<bool>();
      case nlohmann::json::value_t::number_integer:
        return j.get<int64_t>();
      case nlohmann::json::value_t::number_unsigned:
        if (j.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX))
          fail("\"" + key + "\" is an integer too large for a trace: " + quote(j));
        return j.get<int64_t>();
      case nlohmann::json::value_t::number_float:
        return j.get<double>();
      case nlohmann::json::value_t::string:
        return j.get<std::string>();
      case nlohmann::json::value_t::array: {
        std::vector<double> numbers;
        for (const auto& x : j) {
          if (!x.is_number()) fail("\"" + key + "\" must be an array of numbers, got " + quote(j));
          numbers.push_back(x.get<double>());
        }
        return numbers;
      }
      default:
        fail("\"" + key + "\" holds a JSON " + std::string(j.type_name()) +
             ", which a trace field cannot hold");
    }
  }

 private:
  const std::string& file_;
  size_t line_;
};

// The schema of plans/trace.hpp, for the type checks of loading: kind, key, allowed types.
// Fields holding a plan's data ("result", a fluent's "value", a designator's "solution") may
// be any field value: the recorder may store Lisp data typed (TraceRecorder::field) rather
// than printed, so only names, paths and ids are checked.
enum FieldType : unsigned { kNull = 1, kInteger = 2, kString = 4, kFloats = 8 };
struct FieldRule {
  std::string_view kind, key;
  unsigned types;
};
constexpr FieldRule kFieldRules[] = {
    {"task-created", "task", kInteger},
    {"task-created", "parent", kInteger | kNull},
    {"task-created", "path", kString},
    {"task-created", "name", kString},
    {"task-status", "task", kInteger},
    {"task-status", "status", kString},
    {"task-status", "error", kString | kNull},
    {"task-status", "error-type", kString | kNull},
    {"goal", "task", kInteger},
    {"goal", "goal", kString},
    {"goal", "object", kString | kNull},
    {"designator", "task", kInteger},
    {"designator", "designator", kInteger},
    {"designator", "class", kString},
    {"designator", "description", kString},
    {"at-location", "task", kInteger},
    {"at-location", "designator", kInteger | kNull},
    {"at-location", "resolved", kFloats},
    {"at-location", "reached", kFloats},
    {"fluent", "task", kInteger | kNull},
    {"fluent", "name", kString},
    {"belief", "task", kInteger},
    {"belief", "object", kString},
    {"belief", "position", kFloats},
    {"belief", "covariance", kFloats},
    {"world", "event", kString},
    {"world", "subject", kString},
    {"world", "other", kString},
    {"world", "reason", kString},
    {"world", "pose", kFloats},
    {"world", "position", kFloats},
    {"world", "covariance", kFloats},
};

unsigned type_of(const TraceValue& v) {
  if (std::holds_alternative<std::nullptr_t>(v)) return kNull;
  if (std::holds_alternative<int64_t>(v)) return kInteger;
  if (std::holds_alternative<std::string>(v)) return kString;
  if (std::holds_alternative<std::vector<double>>(v)) return kFloats;
  return 0;
}

std::string describe_types(unsigned types) {
  std::string out;
  auto add = [&](unsigned t, const char* name) {
    if (!(types & t)) return;
    if (!out.empty()) out += " or ";
    out += name;
  };
  add(kInteger, "an integer");
  add(kString, "a string");
  add(kFloats, "an array of numbers");
  add(kNull, "null");
  return out;
}

void check_schema(const LineReader& line, const TraceEvent& event, const nlohmann::json& j) {
  for (const FieldRule& rule : kFieldRules) {
    if (rule.kind != event.kind) continue;
    auto it = event.fields.find(std::string(rule.key));
    if (it == event.fields.end() || (type_of(it->second) & rule.types)) continue;
    line.fail("\"" + std::string(rule.key) + "\" of a " + event.kind + " event must be " +
              describe_types(rule.types) + ", got " + quote(j[std::string(rule.key)]));
  }
}

std::map<std::string, TraceValue> read_header(const LineReader& line, std::string_view text) {
  nlohmann::json j = line.parse_object(text);
  auto version = j.find(kVersionKey);
  if (version == j.end())
    line.fail("not an ARPlan trace: the first line has no \"arplan-trace\" key");
  if (!version->is_number_integer() || version->get<int64_t>() != kSchemaVersion)
    line.fail("unsupported trace schema version " + quote(*version) + " (this build reads " +
              std::to_string(kSchemaVersion) + ")");
  std::map<std::string, TraceValue> header;
  for (const auto& [key, value] : j.items())
    if (key != kVersionKey) header.emplace(key, line.field_value(key, value));
  return header;
}

TraceEvent read_event(const LineReader& line, std::string_view text) {
  nlohmann::json j = line.parse_object(text);
  TraceEvent event;
  auto kind = j.find("ev");
  if (kind == j.end()) line.fail("the event has no \"ev\" key (its kind)");
  if (!kind->is_string()) line.fail("\"ev\" must be a string, got " + quote(*kind));
  event.kind = kind->get<std::string>();
  auto time = j.find("t");
  if (time == j.end()) line.fail("the " + event.kind + " event has no \"t\" key (its time)");
  if (!time->is_number()) line.fail("\"t\" must be a number, got " + quote(*time));
  event.time = time->get<double>();
  for (const auto& [key, value] : j.items())
    if (key != "ev" && key != "t") event.fields.emplace(key, line.field_value(key, value));
  check_schema(line, event, j);
  return event;
}

[[noreturn]] void fail_io(const std::string& path, const char* doing) {
  throw TraceFileError(path + ": cannot " + doing + ": " + std::strerror(errno));
}

// Closes on scope exit, so every early throw releases the descriptor.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }

 private:
  int fd_;
};

void write_all(int fd, std::string_view data, const std::string& path) {
  while (!data.empty()) {
    ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_io(path, "write");
    }
    data.remove_prefix(static_cast<size_t>(n));
  }
}

}  // namespace

std::string trace_to_jsonl(const Trace& trace) {
  std::string out;
  std::map<std::string, TraceValue> header = trace.header;
  header[kVersionKey] = kSchemaVersion;
  Fields fields;
  for (const auto& [key, value] : header) fields.emplace_back(key, &value);
  write_object(out, fields, [] { return std::string("the trace header"); });

  for (size_t i = 0; i < trace.events.size(); ++i) {
    const TraceEvent& event = trace.events[i];
    auto where = [&] { return "trace event " + std::to_string(i) + " (" + event.kind + ")"; };
    if (event.fields.count("ev") || event.fields.count("t"))
      throw std::invalid_argument(where() + ": a field may not be named \"ev\" or \"t\"");
    TraceValue kind = event.kind, time = event.time;
    fields.clear();
    for (const auto& [key, value] : event.fields) fields.emplace_back(key, &value);
    fields.emplace_back("ev", &kind);
    fields.emplace_back("t", &time);
    std::sort(fields.begin(), fields.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    write_object(out, fields, where);
  }
  return out;
}

Trace trace_from_jsonl(std::string_view text, const std::string& file_name) {
  Trace trace;
  bool have_header = false;
  size_t line_number = 0;
  while (!text.empty()) {
    size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    LineReader reader(file_name, line_number);
    if (!have_header) {
      trace.header = read_header(reader, line);
      have_header = true;
    } else {
      trace.events.push_back(read_event(reader, line));
    }
  }
  if (!have_header)
    LineReader(file_name, line_number + 1)
        .fail("empty: expected the header line {\"arplan-trace\": 1, ...}");
  return trace;
}

void save_trace_file(const Trace& trace, const std::string& path) {
  write_file_atomically(path, trace_to_jsonl(trace));  // formatted first: it may throw
}

void write_file_atomically(const std::string& path, const std::string& text) {
  std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  {
    FileDescriptor fd(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    // Errors name the target: the temporary file is an implementation detail, removed below.
    if (fd.get() < 0) fail_io(path, "create");
    try {
      write_all(fd.get(), text, path);
      if (::fsync(fd.get()) != 0) fail_io(path, "flush");
      if (::close(fd.release()) != 0) fail_io(path, "close");
    } catch (...) {
      ::unlink(temporary.c_str());
      throw;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    int saved = errno;
    ::unlink(temporary.c_str());
    errno = saved;
    fail_io(path, "replace");
  }
}

Trace load_trace_file(const std::string& path) {
  FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) fail_io(path, "open");
  std::string text;
  char buf[65536];
  for (;;) {
    ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_io(path, "read");
    }
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
  }
  return trace_from_jsonl(text, path);
}

}  // namespace arplan::plans
