// libFuzzer harness for the reader: reads every form of the input and prints each back, in
// both prin1 and princ style. A Lisp error (reader-error, end-of-file, stack-exhausted) is an
// expected outcome; only a crash, a leak or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "runtime/errors.hpp"
#include "runtime/fiber.hpp"
#include "runtime/printer.hpp"
#include "runtime/reader.hpp"
#include "runtime/runtime.hpp"

namespace {

// One runtime serves many inputs: what the reader makes depends only on the text, whether or
// not a symbol was interned before, so a crash still replays alone. Sharing halves the time
// per input. Interned symbols are never collected, so the runtime is replaced once the
// symbol table has grown large.
constexpr size_t kMaxSymbols = 200'000;

arplan::Runtime& runtime() {
  static std::unique_ptr<arplan::Runtime> rt;
  if (!rt || rt->symbol_table().size() > kMaxSymbols) {
    rt.reset();
    rt = std::make_unique<arplan::Runtime>();
  }
  return *rt;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  arplan::Runtime& rt = runtime();
  std::string_view text(reinterpret_cast<const char*>(data), size);
  arplan::run_on_main_stack(rt, [&] {
    arplan::Ctx& cx = rt.main();
    arplan::ContextState state(cx);  // a signalled error leaves the stacks as they were
    try {
      arplan::Reader reader(cx, text, "<fuzz>");
      std::string out;
      while (auto form = reader.read()) {
        out = arplan::print_to_string(cx, *form, true);
        out = arplan::print_to_string(cx, *form, false);
      }
    } catch (arplan::LispThrow&) {
      state.restore(cx);
    }
    // read_from_string from the middle of the text, as the Lisp function does with :start.
    try {
      size_t end = 0;
      arplan::read_from_string(cx, text, size / 2, &end);
    } catch (arplan::LispThrow&) {
      state.restore(cx);
    }
    // The reader never collects; what it made is garbage now, so nothing needs rooting.
    if (rt.heap().wants_collection()) rt.collect(cx);
  });
  return 0;
}
