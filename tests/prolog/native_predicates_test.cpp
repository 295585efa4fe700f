// The native-predicate interface: C++ tables answering queries lazily, indexed by their bound
// arguments, with errors and Lisp callbacks inside.
#include "reasoning/prolog/native_predicates.hpp"

#include <unordered_map>
#include <vector>

#include "tests/prolog/prolog_fixture.hpp"

namespace arplan {
namespace {

using prolog::Answers;
using prolog::PredicateCall;

// A 100,000-row table with a hash index on its key, counting the rows any answer touched.
struct Table {
  std::vector<std::pair<int64_t, int64_t>> rows;
  std::unordered_map<int64_t, size_t> by_key;
  size_t touched = 0;
};

class NativePredicates : public PrologTest {
 protected:
  NativePredicates() {
    for (int64_t k = 0; k < 100000; ++k) {
      table.rows.emplace_back(k, k * k % 977);
      table.by_key[k] = table.rows.size() - 1;
    }
    prolog::define_native_predicate(
        lisp.runtime(), "row", 2, [this](PredicateCall& call) -> Answers {
          if (call.bound(0)) {
            Value key = call.arg(0);
            if (!key.is_fixnum()) return nullptr;
            auto it = table.by_key.find(key.as_fixnum());
            if (it == table.by_key.end()) return nullptr;
            size_t row = it->second;
            return prolog::answer_once([this, row](PredicateCall& c) {
              ++table.touched;
              return c.unify(1, Value::fixnum(table.rows[row].second));
            });
          }
          return [this, i = size_t{0}](PredicateCall& c) mutable {
            while (i < table.rows.size()) {
              auto [k, v] = table.rows[i++];
              ++table.touched;
              if (c.unify(0, Value::fixnum(k)) && c.unify(1, Value::fixnum(v))) return true;
            }
            return false;
          };
        });
  }
  Table table;
};

TEST_F(NativePredicates, KeyBoundQueryDoesNotScan) {
  EXPECT_EQ(values("?v", "(row 31415 ?v)"), "(" + std::to_string(31415LL * 31415 % 977) + ")");
  EXPECT_EQ(table.touched, 1u);
  EXPECT_EQ(all("(row 31415 0)"), "nil");
  EXPECT_EQ(all("(row 123456 ?v)"), "nil");
  EXPECT_EQ(table.touched, 2u);
}

TEST_F(NativePredicates, UnboundKeyEnumeratesLazily) {
  EXPECT_EQ(ev("(lazy-car (lazy-cdr (prolog '(row ?k ?v))))"), "((?k . 1) (?v . 1))");
  EXPECT_EQ(table.touched, 2u);
}

TEST_F(NativePredicates, FailedUnifyUndoesTheAttempt) {
  // Only value 0 rows: the key unifies first and must be undone for every other row.
  EXPECT_EQ(ev("(length (force-ll (prolog '(row ?k 0))))"), "103");
  EXPECT_EQ(table.touched, 100000u);
}

TEST_F(NativePredicates, JoinsWithPrologAndCut) {
  EXPECT_EQ(values("?v", "(and (member ?k (2 3 4)) (row ?k ?v))"), "(4 9 16)");
  EXPECT_EQ(values("?k", "(and (row ?k ?v) (> ?v 900) (cut))"), "(31)");
  EXPECT_EQ(all("(thnot (row 5 25))"), "nil");
}

TEST_F(NativePredicates, ErrorsInsideAreLispErrors) {
  prolog::define_native_predicate(lisp.runtime(), "angry", 1, [](PredicateCall& call) -> Answers {
    type_error(call.cx(), call.arg(0), "a calm argument");
  });
  EXPECT_NE(query_error("(angry 1)").find("type-error: type error: expected a calm argument"),
            std::string::npos);
}

TEST_F(NativePredicates, CannotShadowPrologDefinitions) {
  lisp.eval("(def-fact-group defined () (<- (taken 1)))");
  EXPECT_THROW(prolog::define_native_predicate(lisp.runtime(), "taken", 1,
                                               [](PredicateCall&) -> Answers { return nullptr; }),
               std::invalid_argument);
  EXPECT_NE(error_message("(def-fact-group clash () (<- (row 1 2)))").find("built in"),
            std::string::npos);
}

}  // namespace
}  // namespace arplan
