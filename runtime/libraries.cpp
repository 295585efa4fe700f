// Which code is a library's, and who owns a global name that a deferred library and the user
// both define. The user's definition always holds the global: it is the name the user's code
// calls. A library's code reaches its own functions and macros through uninterned symbols of
// its own, made as it defines them, so a user's later definition of the same name cannot break
// it. Variables stay one: a library's variables are how a program configures it (hooks,
// parameters), so a user's definition sets the value the library reads.
#include "runtime/libraries.hpp"

#include <ostream>

namespace arplan {

LispLibraries::LispLibraries(Runtime& rt) : rt_(rt) { rt_.add_root_set(&roots_); }

LispLibraries::~LispLibraries() { rt_.remove_root_set(&roots_); }

const std::string* LispLibraries::library_file(std::string_view name) {
  for (auto& [file, library] : files_)
    if (*file == name && library == loading_) return file;
  const std::string* file = &file_names_.emplace_back(name);
  files_.emplace(file, loading_);
  return file;
}

SourcePos LispLibraries::user_position(const Ctx& cx, const SourcePos& pos) const {
  if (pos.known() && !is_library_file(pos.file)) return pos;
  for (size_t i = cx.frames.size(); i-- > 0;) {
    const SourcePos* site = cx.frames[i].call_site;
    if (site && site->known() && !is_library_file(site->file)) return *site;
  }
  return pos;
}

void LispLibraries::defer(std::string name, std::function<void(Ctx&)> load) {
  Library& library = libraries_.emplace_back(Library{std::move(name), {}});
  pending_.emplace_back(&library, std::move(load));
}

bool LispLibraries::load_pending(Ctx& cx) {
  if (pending_.empty()) return false;
  std::vector<std::pair<Library*, std::function<void(Ctx&)>>> loads;
  loads.swap(pending_);  // taken first: the library's own definitions must not load it again
  struct Loading {
    Library*& slot;
    Library* saved;
    ~Loading() { slot = saved; }
  };
  for (auto& [library, load] : loads) {
    Loading scope{loading_, loading_};
    loading_ = library;
    load(cx);
  }
  return true;
}

Symbol* LispLibraries::own_symbol(Library& library, Symbol* name) {
  auto it = library.own.find(name);
  if (it != library.own.end()) return it->second;
  Value own = rt_.make_symbol(name->name);
  roots_.push_back(own);
  return library.own.emplace(name, own.as<Symbol>()).first->second;
}

bool LispLibraries::clash(Kind kind, uint8_t others) {
  switch (kind) {
    case kFunction:
      return others != 0;
    case kMacro:
      return (others & (kFunction | kMacro)) != 0;
    case kVariable:
      return (others & (kFunction | kVariable)) != 0;
  }
  return false;
}

bool LispLibraries::library_defines(Symbol* name, Kind kind) {
  Owner& owner = defined_by_.try_emplace(name, Owner{loading_, 0}).first->second;
  owner.kinds |= kind;
  auto user = user_defined_.find(name);
  if (user == user_defined_.end() || !clash(kind, user->second)) return true;
  note_shadowed(name, *loading_, kind);
  return false;
}

LispLibraries::Library* LispLibraries::user_defines(Symbol* name, Kind kind) {
  if (name->flags & Symbol::kInterned) user_defined_[name] |= kind;
  auto owner = defined_by_.find(name);
  if (owner == defined_by_.end() || !clash(kind, owner->second.kinds)) return nullptr;
  note_shadowed(name, *owner->second.library, kind);
  return owner->second.library;
}

void LispLibraries::note_shadowed(Symbol* name, const Library& library, Kind kind) {
  if (!noted_.insert(name).second) return;
  *rt_.errors << "note: the user's definition of " << name->name << " shadows " << library.name
              << "'s; " << library.name
              << (kind == kVariable ? "'s code sees the user's value\n" : " keeps using its own\n");
}

void LispLibraries::define_function(Ctx&, Symbol* name, Value function) {
  if (loading_) {
    own_symbol(*loading_, name)->value = function;
    if (library_defines(name, kFunction)) name->value = function;
    return;
  }
  if (Library* library = user_defines(name, kFunction)) {
    // A function replaces a macro of the same name, as in Common Lisp; the library keeps its
    // macro on its own symbol.
    auto own = library->own.find(name);
    if (own != library->own.end() && name->macro == own->second->macro) name->macro = Value::nil();
  }
  name->value = function;
}

void LispLibraries::define_macro(Ctx&, Symbol* name, Value expander) {
  if (loading_) {
    own_symbol(*loading_, name)->macro = expander;
    if (library_defines(name, kMacro)) name->macro = expander;
    return;
  }
  if (Library* library = user_defines(name, kMacro)) {
    auto own = library->own.find(name);
    if (own != library->own.end() && !name->value.is_unbound() && name->value == own->second->value)
      name->value = Value::unbound();
  }
  name->macro = expander;
}

void LispLibraries::define_variable(Ctx&, Symbol* name, Value value) {
  if (loading_) {
    if (library_defines(name, kVariable)) name->value = value;
    return;
  }
  user_defines(name, kVariable);
  name->value = value;
}

bool LispLibraries::defvar_assigns(Ctx&, Symbol* name) {
  if (loading_) return library_defines(name, kVariable) && name->value.is_unbound();
  if (name->value.is_unbound()) return true;
  auto owner = defined_by_.find(name);
  auto user = user_defined_.find(name);
  return owner != defined_by_.end() && clash(kVariable, owner->second.kinds) &&
         (user == user_defined_.end() || !(user->second & kVariable));
}

Symbol* LispLibraries::resolve(const std::string* file, Symbol* name, bool macro) const {
  if (!file) return name;
  auto it = files_.find(file);
  if (it == files_.end() || !it->second) return name;
  auto own = it->second->own.find(name);
  if (own == it->second->own.end()) return name;
  Symbol* mine = own->second;
  return (macro ? is_function(mine->macro) : !mine->value.is_unbound()) ? mine : name;
}

}  // namespace arplan
