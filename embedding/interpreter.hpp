// The embedding API: what a host program (and the `rpl` program) needs to run Lisp code.
//   arplan::Interpreter lisp;
//   lisp.define_native("twice", [](arplan::Interpreter& in, const arplan::Args& a) {
//     return in.integer(2 * in.to_integer(a[0])); }, 1, "Doubles an integer.");
//   std::cout << lisp.print(lisp.eval("(twice 21)")) << "\n";   // 42
// Errors come back as arplan::Error, carrying the Lisp message, position and backtrace.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/runtime.hpp"

namespace arplan {

class Error : public std::runtime_error {
 public:
  Error(std::string report, std::string condition_type, std::string message,
        std::vector<std::string> backtrace)
      : std::runtime_error(std::move(report)),
        condition_type_(std::move(condition_type)),
        message_(std::move(message)),
        backtrace_(std::move(backtrace)) {}
  // The condition's type, e.g. "unbound-variable", and its message alone.
  const std::string& condition_type() const { return condition_type_; }
  const std::string& message() const { return message_; }
  // Lisp frames, innermost first: "fact (fact.rpl:3:5)".
  const std::vector<std::string>& backtrace() const { return backtrace_; }

 private:
  std::string condition_type_, message_;
  std::vector<std::string> backtrace_;
};

using Args = std::vector<Handle>;

class Interpreter {
 public:
  struct Options {
    Limits limits;
    bool sandboxed = false;          // refuse every native declared NativeAccess::FileSystem
    std::ostream* output = nullptr;  // *standard-output*; std::cout when null
    std::ostream* errors = nullptr;  // *error-output*; std::cerr when null
  };
  Interpreter();
  explicit Interpreter(Options options);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // Reads and evaluates every form; returns the last value. Throws Error.
  Handle eval(std::string_view code, std::string_view source_name = "<string>");
  Handle load_file(const std::string& path);

  using HostFunction = std::function<Handle(Interpreter&, const Args&)>;
  // A native that touches the file system must pass NativeAccess::FileSystem: a sandboxed
  // interpreter then refuses it before it runs, with the same error as every other such native.
  void define_native(std::string_view name, HostFunction fn, Arity arity, std::string doc,
                     NativeAccess access = NativeAccess::HeapOnly);

  Handle call(std::string_view function_name, const Args& args);
  Handle call(const Handle& function, const Args& args);

  // Conversions.
  Handle integer(int64_t n);
  Handle real(double d);
  Handle string(std::string_view s);
  Handle symbol(std::string_view name);
  Handle nil();
  int64_t to_integer(const Handle& h);  // throws Error unless an integer
  double to_real(const Handle& h);
  std::string to_string(const Handle& h);  // a string's contents; throws Error otherwise
  bool truthy(const Handle& h) const { return h.get().truthy(); }
  std::string print(const Handle& h, bool escape = true);

  // For the REPL: completions of a symbol prefix, interruption (async-signal-safe), limits.
  std::vector<std::string> complete(std::string_view prefix) const;
  void interrupt() { rt_->interrupt_requested.store(true, std::memory_order_relaxed); }
  Limits& limits() { return rt_->limits; }
  // True when `code` is an incomplete form (unbalanced parentheses or an open string).
  bool incomplete(std::string_view code);

  Runtime& runtime() { return *rt_; }

 private:
  static Value call_host_function(Ctx& cx, const Value* args, int nargs);
  template <class Body>
  Value guarded(Body&& body);
  void begin_evaluation();
  std::unique_ptr<Runtime> rt_;
  // While a host function runs, the context that called it (a plan task's, say): the API's
  // calls from inside it run there, on that context's own stack, not on the main one.
  Ctx* host_caller_ = nullptr;
  std::vector<std::unique_ptr<HostFunction>> host_functions_;
  std::vector<std::unique_ptr<std::string>> docs_;
};

}  // namespace arplan
