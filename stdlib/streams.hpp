// Streams for the text I/O natives: the stdout/stderr stream objects, string output and input
// streams, and the stream-designator rules the printing functions share. Also the internal
// wiring between the three text I/O files (streams.cpp, io.cpp, format.cpp).
#pragma once

#include <string>
#include <string_view>

#include "runtime/runtime.hpp"

namespace arplan {

// The value of *standard-output* in cx.
Value standard_output(Ctx& cx);

// Resolves an output stream designator: nil and t mean *standard-output*. Type error when
// the result is not an output stream.
Stream* output_stream(Ctx& cx, Value designator);
// A string input stream, or a type error.
Stream* input_stream(Ctx& cx, Value stream);

// Writes to a stream designator.
void write_string(Ctx& cx, Value stream, std::string_view s);
// Whether the stream's last output ended a line (or it has none yet); for fresh-line and ~&.
bool at_line_start(Ctx& cx, Value stream);
// The column the next character written will land in (0-based); for ~t.
size_t output_column(Ctx& cx, Value stream);

Value make_stream(Runtime& rt, Stream::Kind kind, std::string_view contents = {});

// Interprets a format control string with its arguments, appending to out. `line_start` says
// whether the destination is at the start of a line (for ~&); `column` where it is (for ~t).
void format_into(Ctx& cx, std::string& out, std::string_view control, const Value* args, int nargs,
                 bool line_start, size_t column);

void register_streams(Runtime& rt);
void register_format(Runtime& rt);

}  // namespace arplan
