// Saving and loading execution traces as JSON Lines (the format plans/trace.hpp describes).
// Output is byte-for-byte deterministic, and saving then loading gives an equal Trace, so a
// golden trace file diffs cleanly against a fresh projection.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "plans/trace.hpp"

namespace arplan::plans {

// A trace file that cannot be read or written; the message is "file:line: what" (or
// "file: what" when no line is at fault).
class TraceFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The trace as JSON Lines, the header first, each line ending in '\n'. Throws
// std::invalid_argument for what the format cannot hold: a non-finite float, or an event
// field named "ev" or "t".
std::string trace_to_jsonl(const Trace& trace);

// Parses JSON Lines text; `file_name` only names the source in error messages.
Trace trace_from_jsonl(std::string_view text, const std::string& file_name);

// Writes a temporary file beside `path`, flushes it to disk, then renames it over `path`, so
// an existing file is replaced whole or not at all. Throws TraceFileError.
void save_trace_file(const Trace& trace, const std::string& path);
// The same for any text (a task tree's DOT file): whole or not at all. Throws TraceFileError.
void write_file_atomically(const std::string& path, const std::string& text);
Trace load_trace_file(const std::string& path);

}  // namespace arplan::plans
