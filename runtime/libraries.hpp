// Lisp compiled into the program (the prelude, the Prolog bindings, the plan layer) as the
// runtime sees it: which source files are a library's, so that an error is reported at the
// user's form that called into one; and, for libraries loaded on first need, which global
// names each defines, so that a user's definition of the same name wins in either order.
#pragma once

#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "runtime/runtime.hpp"

namespace arplan {

class LispLibraries {
 public:
  explicit LispLibraries(Runtime& rt);
  ~LispLibraries();
  LispLibraries(const LispLibraries&) = delete;
  LispLibraries& operator=(const LispLibraries&) = delete;

  // --- source files
  // The interned name of a library's source file: never the entry a user's file of the same
  // name gets, so that only the library's own code counts as the library's.
  const std::string* library_file(std::string_view name);
  bool is_library_file(const std::string* file) const { return files_.count(file) != 0; }
  // Where an error should be reported: the innermost frame that was called from the user's
  // code, when `pos` lies in a library; `pos` itself otherwise.
  SourcePos user_position(const Ctx& cx, const SourcePos& pos) const;

  // --- libraries loaded on first need (Runtime::defer_library)
  void defer(std::string name, std::function<void(Ctx&)> load);
  // Runs every pending load; false when none was pending.
  bool load_pending(Ctx& cx);
  bool pending() const { return !pending_.empty(); }

  // --- definitions of global names (%defun, %defmacro, %defparameter and defvar)
  // Each installs the definition where it belongs: a definition made while a deferred library
  // loads is the library's and goes to its own symbol for the name (see own_symbol), and to
  // the name itself unless the user defined it; a definition of the user's goes to the name,
  // with a note on stderr, once per name, when a library defines it too.
  void define_function(Ctx& cx, Symbol* name, Value function);
  void define_macro(Ctx& cx, Symbol* name, Value expander);
  void define_variable(Ctx& cx, Symbol* name, Value value);
  // Whether a defvar of `name` should assign its value: when it is unbound, and also when the
  // value is a deferred library's and this is the user's first definition of the name.
  bool defvar_assigns(Ctx& cx, Symbol* name);

  // The symbol whose value (or, with `macro`, whose macro) code read from `file` means by
  // `name`: a deferred library's code means its own definition of a function or macro it
  // defines, whatever the user defined; any other code means the name itself.
  Symbol* resolve(const std::string* file, Symbol* name, bool macro) const;

 private:
  struct Library {
    std::string name;  // as notes name it: "the plan layer"
    // The library's own symbol for each function and macro it defines: uninterned, named as
    // the global, holding the library's definition even when the user's replaces the global's.
    std::unordered_map<Symbol*, Symbol*> own;
  };

  // What a definition defines. A variable and a macro of one name live side by side (one in
  // the value, one in the macro slot); a function clashes with both.
  enum Kind : uint8_t { kFunction = 1, kMacro = 2, kVariable = 4 };
  static bool clash(Kind kind, uint8_t others);
  struct Owner {
    Library* library;
    uint8_t kinds;
  };

  Symbol* own_symbol(Library& library, Symbol* name);
  // The library's definition of `name`, made while it loads; false when it must leave the
  // global to the user's definition.
  bool library_defines(Symbol* name, Kind kind);
  // The user's definition: the library that defined a clashing `name` before, if any.
  Library* user_defines(Symbol* name, Kind kind);
  void note_shadowed(Symbol* name, const Library& library, Kind kind);

  Runtime& rt_;
  std::deque<std::string> file_names_;
  std::unordered_map<const std::string*, Library*> files_;  // nullptr: always loaded (prelude)
  std::deque<Library> libraries_;
  std::vector<std::pair<Library*, std::function<void(Ctx&)>>> pending_;
  Library* loading_ = nullptr;
  std::unordered_map<Symbol*, Owner> defined_by_;      // global -> the deferred library defining it
  std::unordered_map<Symbol*, uint8_t> user_defined_;  // global -> what the user's code defined
  std::unordered_set<Symbol*> noted_;
  std::vector<Value> roots_;  // the libraries' own symbols
};

}  // namespace arplan
