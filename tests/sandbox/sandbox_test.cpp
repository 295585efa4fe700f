// The sandbox keeps Lisp code away from files. Every native that declares file-system access is
// refused with the one error, and touches nothing; every native that does not declare it is
// called with file names for arguments under a tripwire on libc's file calls, which must stay
// quiet. The natives are those of the rpl program (the interpreter, Prolog, the plan layer and
// rpl's own, installed by the same function rpl calls) and, when built, the simulator's
// projection, which use-world would install. tests/cli checks the refusals through rpl itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/rpl_lisp.hpp"
#include "embedding/interpreter.hpp"
#include "file_system_tripwire.hpp"
#if ARPLAN_WITH_SIM
#include "sim/projection.hpp"
#include "sim/world_file.hpp"
#endif

namespace arplan {
namespace {

// A file that exists, so a native that opens its argument would succeed in reading it.
const std::string kBait = std::string(ARPLAN_SOURCE_DIR) + "/examples/worlds/kitchen.rpl";

struct SandboxedLisp {
  SandboxedLisp() : lisp(options()) {
    cli::install_rpl_lisp(lisp);
#if ARPLAN_WITH_SIM
    sim::install_projection(lisp.runtime(), sim::load_world_file(kBait), 1);
#endif
    lisp.eval("*top-level-plans*");  // loads the plan layer's deferred Lisp
  }
  Interpreter::Options options() {
    Interpreter::Options o;
    o.sandboxed = true;
    o.output = &out;
    o.errors = &out;
    return o;
  }
  std::ostringstream out;
  Interpreter lisp;
};

std::vector<std::string> natives(Interpreter& lisp, NativeAccess access) {
  std::vector<std::string> names;
  for (const auto& [name, s] : lisp.runtime().symbol_table())
    if (s->value.is(Type::Native) && s->value.as<Native>()->access == access) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

// The argument lists a native is probed with: file names, in each arity it takes up to three.
std::vector<Args> probes(Interpreter& lisp, const std::string& name) {
  const Native* n = lisp.runtime().intern(name)->value.as<Native>();
  const int most = n->max_args < 0 ? n->min_args + 2 : std::min<int>(n->max_args, n->min_args + 2);
  std::vector<Args> out;
  for (int count = n->min_args; count <= std::min(most, 3); ++count)
    out.emplace_back(static_cast<size_t>(count), lisp.string(kBait));
  return out;
}

struct Touch {
  std::string native;
  std::vector<std::string> paths;
};

// Calls each native with each probe while the tripwire is armed; returns those that touched a
// file. Their errors are expected (most natives want other arguments) and ignored.
std::vector<Touch> touches(Interpreter& lisp, const std::vector<std::string>& names) {
  std::vector<Touch> found;
  for (const std::string& name : names) {
    for (const Args& args : probes(lisp, name)) {
      testing::arm_file_system_tripwire();
      try {
        lisp.call(name, args);
      } catch (...) {
      }
      std::vector<std::string> paths = testing::disarm_file_system_tripwire();
      if (!paths.empty()) {
        found.push_back({name, std::move(paths)});
        break;
      }
    }
  }
  return found;
}

std::string describe(const std::vector<Touch>& found) {
  std::string text;
  for (const Touch& t : found) {
    text += t.native + " touched";
    for (const std::string& p : t.paths) text += " " + p;
    text += "\n";
  }
  return text;
}

TEST(Sandbox, EveryNativeThatDeclaresFileAccessIsRefusedWithTheOneErrorAndTouchesNothing) {
  SandboxedLisp s;
  const std::vector<std::string> declared = natives(s.lisp, NativeAccess::FileSystem);
  EXPECT_NE(std::find(declared.begin(), declared.end(), "load"), declared.end());
  std::string listed = "(";
  for (const std::string& n : declared) listed += (listed.size() > 1 ? " " : "") + n;
  EXPECT_EQ(s.lisp.print(s.lisp.eval("(%file-system-natives)")), listed + ")");
  for (const std::string& name : declared) {
    for (const Args& args : probes(s.lisp, name)) {
      testing::arm_file_system_tripwire();
      try {
        s.lisp.call(name, args);
        ADD_FAILURE() << name << " ran in the sandbox";
      } catch (const Error& e) {
        EXPECT_EQ(e.condition_type(), "file-error") << name;
        EXPECT_EQ(e.message(), name + ": file access is disabled in the sandbox");
      }
      EXPECT_EQ(testing::disarm_file_system_tripwire(), std::vector<std::string>{}) << name;
    }
  }
}

TEST(Sandbox, TheRefusalIsALispFileErrorAtTheCallersPosition) {
  SandboxedLisp s;
  EXPECT_EQ(
      s.lisp.print(
          s.lisp.eval(
              "(handler-case (load \"/etc/hostname\") (file-error (c) (format nil \"~a\" c)))"),
          false),
      "load: file access is disabled in the sandbox");
  try {
    s.lisp.eval("\n  (load \"/etc/hostname\")", "plan.rpl");
    FAIL() << "load ran in the sandbox";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("plan.rpl:2:3: ", 0), 0u) << e.what();
  }
}

TEST(Sandbox, NoNativeThatDeclaresNoFileAccessTouchesTheFileSystem) {
  SandboxedLisp s;
  const std::vector<std::string> rest = natives(s.lisp, NativeAccess::HeapOnly);
  EXPECT_GT(rest.size(), 300u);  // the probe reached every library's natives
  EXPECT_EQ(describe(touches(s.lisp, rest)), "");
}

// The probe has teeth: a native that reads its argument without declaring it is found.
TEST(Sandbox, TheProbeFindsANativeThatOpensAFileWithoutDeclaringIt) {
  SandboxedLisp s;
  s.lisp.define_native(
      "first-line-of",
      [](Interpreter& in, const Args& a) {
        std::ifstream file(in.to_string(a[0]));
        std::string line;
        std::getline(file, line);
        return in.string(line);
      },
      1, "Reads a file, though it does not say so.");
  const std::vector<Touch> found = touches(s.lisp, {"car", "first-line-of", "length"});
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found[0].native, "first-line-of");
  EXPECT_EQ(found[0].paths, std::vector<std::string>{kBait});
}

}  // namespace
}  // namespace arplan
