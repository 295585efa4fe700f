// The `--name value` flags of rpl's subcommands that run in the simulator's world (rpl
// experiment, in the learning module and in rpl itself): parsed once, read by name, numbers
// checked, every mistake a UsageError whose message the command prints with its usage.
#pragma once

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace arplan::sim {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Flags = std::multimap<std::string, std::string>;

// args[first...] as `--name value` pairs; only the `known` names, each once unless it is in
// `repeatable`.
inline Flags parse_flags(const std::vector<std::string>& args, size_t first,
                         std::initializer_list<const char*> known,
                         std::initializer_list<const char*> repeatable = {}) {
  auto among = [](const std::string& a, std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (a == n) return true;
    return false;
  };
  Flags flags;
  for (size_t i = first; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!among(a, known)) throw UsageError("unknown argument '" + a + "'");
    if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
    if (!among(a, repeatable) && flags.count(a)) throw UsageError(a + " given twice");
    flags.emplace(a, args[++i]);
  }
  return flags;
}

// The value of flag `name` (the first, for a repeatable one), or null when it is not given.
inline const std::string* flag(const Flags& f, const std::string& name) {
  const auto it = f.find(name);
  return it == f.end() ? nullptr : &it->second;
}

inline double number(const std::string& text, const std::string& what) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw UsageError(what + " expects a number, got '" + text + "'");
  return v;
}

// Flag `name` as an integer from lo to hi, or `fallback` when it is not given.
inline long count(const Flags& f, const std::string& name, long fallback, long lo, long hi) {
  const std::string* text = flag(f, name);
  if (!text) return fallback;
  long v = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
  if (ec != std::errc() || end != text->data() + text->size() || v < lo || v > hi)
    throw UsageError(name + " expects an integer from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got '" + *text + "'");
  return v;
}

}  // namespace arplan::sim
