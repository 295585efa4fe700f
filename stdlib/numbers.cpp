// Numbers: 62-bit fixnums that signal "integer overflow" instead of wrapping, and doubles.
// Integer division that is exact stays an integer; otherwise the result is a float. Mixed
// comparisons are exact, since a fixnum can be too large for a double to represent.
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "runtime/runtime.hpp"
#include "stdlib/keyword_args.hpp"
#include "stdlib/registry.hpp"

namespace arplan {

namespace {

[[noreturn]] void overflow(Ctx& cx) {
  signal_error(cx, cx.rt.sym.arithmetic_error, "integer overflow");
}
[[noreturn]] void division_by_zero(Ctx& cx) {
  signal_error(cx, cx.rt.sym.division_by_zero, "division by zero");
}

inline Value fixnum(Ctx& cx, int64_t n) {
  if (!fits_fixnum(n)) overflow(cx);
  return Value::fixnum(n);
}
inline bool is_float(Value v) { return v.is(Type::Float); }
inline double float_of(Value v) { return v.as<Float>()->value; }
inline Value t(Ctx& cx) { return Value::object(cx.rt.sym.t); }
inline Value boolean(Ctx& cx, bool b) { return b ? t(cx) : Value::nil(); }

inline void check_number(Ctx& cx, Value v) {
  if (!v.is_number()) type_error(cx, v, "a number");
}
inline Value make_real(Ctx& cx, double d) { return cx.rt.make_float(d); }

// An integral double as a fixnum, for the quotients of floor and friends.
Value integer_from_double(Ctx& cx, double d) {
  if (!(d >= -0x1p61 && d < 0x1p61)) overflow(cx);
  return Value::fixnum(static_cast<int64_t>(d));
}

Value add2(Ctx& cx, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return fixnum(cx, a.as_fixnum() + b.as_fixnum());
  return make_real(cx, as_real(cx, a) + as_real(cx, b));
}
Value sub2(Ctx& cx, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return fixnum(cx, a.as_fixnum() - b.as_fixnum());
  return make_real(cx, as_real(cx, a) - as_real(cx, b));
}
Value mul2(Ctx& cx, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t r;
    if (__builtin_mul_overflow(a.as_fixnum(), b.as_fixnum(), &r)) overflow(cx);
    return fixnum(cx, r);
  }
  return make_real(cx, as_real(cx, a) * as_real(cx, b));
}
Value div2(Ctx& cx, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) {
    int64_t x = a.as_fixnum(), y = b.as_fixnum();
    if (y == 0) division_by_zero(cx);
    if (x % y == 0) return fixnum(cx, x / y);
    return make_real(cx, static_cast<double>(x) / static_cast<double>(y));
  }
  double y = as_real(cx, b);
  double x = as_real(cx, a);
  if (y == 0.0) division_by_zero(cx);
  return make_real(cx, x / y);
}

// -1, 0, 1, or 2 when unordered (a NaN).
int compare(Ctx& cx, Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) {
    return (a.as_fixnum() > b.as_fixnum()) - (a.as_fixnum() < b.as_fixnum());
  }
  if (is_float(a) && is_float(b)) {
    double x = float_of(a), y = float_of(b);
    if (std::isnan(x) || std::isnan(y)) return 2;
    return (x > y) - (x < y);
  }
  check_number(cx, a);
  check_number(cx, b);
  bool flip = is_float(a);
  int64_t i = flip ? b.as_fixnum() : a.as_fixnum();
  double d = flip ? float_of(a) : float_of(b);
  int r;
  if (std::isnan(d)) return 2;
  if (d >= 0x1p62) {
    r = -1;
  } else if (d < -0x1p62) {
    r = 1;
  } else {
    double fl = std::floor(d);
    int64_t fi = static_cast<int64_t>(fl);
    r = i < fi ? -1 : i > fi ? 1 : (d > fl ? -1 : 0);
  }
  return flip ? -r : r;
}

template <class Accept>
Value compare_chain(Ctx& cx, const Value* a, int n, Accept accept) {
  if (n == 1) check_number(cx, a[0]);
  bool ok = true;
  for (int i = 0; i + 1 < n; ++i) {
    if (!accept(compare(cx, a[i], a[i + 1])))
      ok = false;  // keep going: later args are type-checked
  }
  return boolean(cx, ok);
}

Value num_eq(Ctx& cx, const Value* a, int n) {
  if (n == 2 && a[0].is_fixnum() && a[1].is_fixnum()) return boolean(cx, a[0] == a[1]);
  return compare_chain(cx, a, n, [](int c) { return c == 0; });
}
Value num_lt(Ctx& cx, const Value* a, int n) {
  if (n == 2 && a[0].is_fixnum() && a[1].is_fixnum()) {
    return boolean(cx, a[0].as_fixnum() < a[1].as_fixnum());
  }
  return compare_chain(cx, a, n, [](int c) { return c == -1; });
}
Value num_gt(Ctx& cx, const Value* a, int n) {
  if (n == 2 && a[0].is_fixnum() && a[1].is_fixnum()) {
    return boolean(cx, a[0].as_fixnum() > a[1].as_fixnum());
  }
  return compare_chain(cx, a, n, [](int c) { return c == 1; });
}
Value num_le(Ctx& cx, const Value* a, int n) {
  if (n == 2 && a[0].is_fixnum() && a[1].is_fixnum()) {
    return boolean(cx, a[0].as_fixnum() <= a[1].as_fixnum());
  }
  return compare_chain(cx, a, n, [](int c) { return c == -1 || c == 0; });
}
Value num_ge(Ctx& cx, const Value* a, int n) {
  if (n == 2 && a[0].is_fixnum() && a[1].is_fixnum()) {
    return boolean(cx, a[0].as_fixnum() >= a[1].as_fixnum());
  }
  return compare_chain(cx, a, n, [](int c) { return c == 1 || c == 0; });
}
Value num_ne(Ctx& cx, const Value* a, int n) {
  if (n == 1) check_number(cx, a[0]);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (compare(cx, a[i], a[j]) == 0) return Value::nil();
    }
  }
  return t(cx);
}

Value plus(Ctx& cx, const Value* a, int n) {
  if (n == 0) return Value::fixnum(0);
  Value acc = a[0];
  check_number(cx, acc);
  for (int i = 1; i < n; ++i) acc = add2(cx, acc, a[i]);
  return acc;
}
Value times(Ctx& cx, const Value* a, int n) {
  if (n == 0) return Value::fixnum(1);
  Value acc = a[0];
  check_number(cx, acc);
  for (int i = 1; i < n; ++i) acc = mul2(cx, acc, a[i]);
  return acc;
}
Value minus(Ctx& cx, const Value* a, int n) {
  if (n == 1) return sub2(cx, Value::fixnum(0), a[0]);
  Value acc = a[0];
  for (int i = 1; i < n; ++i) acc = sub2(cx, acc, a[i]);
  return acc;
}
Value divide(Ctx& cx, const Value* a, int n) {
  if (n == 1) return div2(cx, Value::fixnum(1), a[0]);
  Value acc = a[0];
  for (int i = 1; i < n; ++i) acc = div2(cx, acc, a[i]);
  return acc;
}
Value one_plus(Ctx& cx, const Value* a, int) { return add2(cx, a[0], Value::fixnum(1)); }
Value one_minus(Ctx& cx, const Value* a, int) { return sub2(cx, a[0], Value::fixnum(1)); }

Value abs_(Ctx& cx, const Value* a, int) {
  if (a[0].is_fixnum())
    return fixnum(cx, a[0].as_fixnum() < 0 ? -a[0].as_fixnum() : a[0].as_fixnum());
  return make_real(cx, std::fabs(as_real(cx, a[0])));
}
Value max_(Ctx& cx, const Value* a, int n) {
  Value best = a[0];
  check_number(cx, best);
  for (int i = 1; i < n; ++i) {
    if (compare(cx, a[i], best) == 1) best = a[i];
  }
  return best;
}
Value min_(Ctx& cx, const Value* a, int n) {
  Value best = a[0];
  check_number(cx, best);
  for (int i = 1; i < n; ++i) {
    if (compare(cx, a[i], best) == -1) best = a[i];
  }
  return best;
}

enum class Rounding { Floor, Ceiling, Truncate, Round };

// The quotient and remainder of floor, ceiling, truncate and round, as two values.
Value divide_rounding(Ctx& cx, const Value* a, int n, Rounding mode) {
  Value num = a[0];
  Value den = n > 1 ? a[1] : Value::fixnum(1);
  Value q, r;
  if (num.is_fixnum() && den.is_fixnum()) {
    int64_t x = num.as_fixnum(), y = den.as_fixnum();
    if (y == 0) division_by_zero(cx);
    int64_t qi = x / y, ri = x % y;
    if (ri != 0) {
      bool negative = (ri < 0) != (y < 0);  // the true quotient is below qi
      switch (mode) {
        case Rounding::Floor:
          if (negative) qi -= 1, ri += y;
          break;
        case Rounding::Ceiling:
          if (!negative) qi += 1, ri -= y;
          break;
        case Rounding::Truncate:
          break;
        case Rounding::Round: {
          // |2r| against |y|, without overflow since both fit 62 bits.
          int64_t twice = 2 * (ri < 0 ? -ri : ri), ay = y < 0 ? -y : y;
          if (twice > ay || (twice == ay && (qi & 1))) {
            if (negative) {
              qi -= 1, ri += y;
            } else {
              qi += 1, ri -= y;
            }
          }
          break;
        }
      }
    }
    q = fixnum(cx, qi);
    r = Value::fixnum(ri);
  } else {
    double x = as_real(cx, num), y = as_real(cx, den);
    if (y == 0.0) division_by_zero(cx);
    double v = x / y, qd;
    switch (mode) {
      case Rounding::Floor:
        qd = std::floor(v);
        break;
      case Rounding::Ceiling:
        qd = std::ceil(v);
        break;
      case Rounding::Truncate:
        qd = std::trunc(v);
        break;
      default:
        qd = std::nearbyint(v);
        break;  // the default rounding mode: ties to even
    }
    q = integer_from_double(cx, qd);
    r = make_real(cx, x - qd * y);
  }
  cx.mv[0] = q;
  cx.mv[1] = r;
  cx.mv_count = 2;
  return q;
}

Value floor_(Ctx& cx, const Value* a, int n) { return divide_rounding(cx, a, n, Rounding::Floor); }
Value ceiling_(Ctx& cx, const Value* a, int n) {
  return divide_rounding(cx, a, n, Rounding::Ceiling);
}
Value truncate_(Ctx& cx, const Value* a, int n) {
  return divide_rounding(cx, a, n, Rounding::Truncate);
}
Value round_(Ctx& cx, const Value* a, int n) { return divide_rounding(cx, a, n, Rounding::Round); }

Value mod_(Ctx& cx, const Value* a, int) {
  if (a[0].is_fixnum() && a[1].is_fixnum()) {
    int64_t x = a[0].as_fixnum(), y = a[1].as_fixnum();
    if (y == 0) division_by_zero(cx);
    int64_t r = x % y;
    if (r != 0 && ((r < 0) != (y < 0))) r += y;
    return Value::fixnum(r);
  }
  divide_rounding(cx, a, 2, Rounding::Floor);
  cx.mv_count = 1;
  return cx.mv[1];
}
Value rem_(Ctx& cx, const Value* a, int) {
  if (a[0].is_fixnum() && a[1].is_fixnum()) {
    if (a[1].as_fixnum() == 0) division_by_zero(cx);
    return Value::fixnum(a[0].as_fixnum() % a[1].as_fixnum());
  }
  divide_rounding(cx, a, 2, Rounding::Truncate);
  cx.mv_count = 1;
  return cx.mv[1];
}

int64_t gcd2(int64_t x, int64_t y) {
  if (x < 0) x = -x;
  if (y < 0) y = -y;
  while (y != 0) {
    int64_t r = x % y;
    x = y;
    y = r;
  }
  return x;
}
Value gcd_(Ctx& cx, const Value* a, int n) {
  int64_t g = 0;
  for (int i = 0; i < n; ++i) g = gcd2(g, as_fixnum(cx, a[i]));
  return fixnum(cx, g);
}
Value lcm_(Ctx& cx, const Value* a, int n) {
  int64_t l = 1;
  for (int i = 0; i < n; ++i) {
    int64_t x = as_fixnum(cx, a[i]);
    if (x < 0) x = -x;
    if (x == 0) return Value::fixnum(0);
    int64_t r;
    if (__builtin_mul_overflow(l / gcd2(l, x), x, &r)) overflow(cx);
    l = fixnum(cx, r).as_fixnum();
  }
  return Value::fixnum(l);
}

Value expt_(Ctx& cx, const Value* a, int) {
  Value base = a[0], power = a[1];
  if (base.is_fixnum() && power.is_fixnum()) {
    int64_t b = base.as_fixnum(), e = power.as_fixnum();
    if (e < 0) {
      if (b == 0) division_by_zero(cx);
      if (b == 1 || b == -1) return Value::fixnum((e & 1) ? b : 1);
      return make_real(cx, std::pow(static_cast<double>(b), static_cast<double>(e)));
    }
    int64_t result = 1;
    while (e > 0) {
      if (e & 1 && __builtin_mul_overflow(result, b, &result)) overflow(cx);
      e >>= 1;
      if (e > 0 && __builtin_mul_overflow(b, b, &b)) overflow(cx);  // b*b is still needed
    }
    return fixnum(cx, result);
  }
  double b = as_real(cx, base), e = as_real(cx, power);
  if (b < 0 && e != std::floor(e)) {
    signal_error(cx, cx.rt.sym.arithmetic_error, "expt of a negative number to a fractional power");
  }
  if (b == 0 && e < 0) division_by_zero(cx);
  return make_real(cx, std::pow(b, e));
}

Value sqrt_(Ctx& cx, const Value* a, int) {
  double x = as_real(cx, a[0]);
  if (x < 0) signal_error(cx, cx.rt.sym.arithmetic_error, "sqrt of a negative number");
  return make_real(cx, std::sqrt(x));
}
Value isqrt_(Ctx& cx, const Value* a, int) {
  int64_t x = as_fixnum(cx, a[0]);
  if (x < 0) type_error(cx, a[0], "a non-negative integer");
  int64_t r = static_cast<int64_t>(std::sqrt(static_cast<double>(x)));
  while (r * r > x) --r;
  while ((r + 1) * (r + 1) <= x) ++r;
  return Value::fixnum(r);
}
Value exp_(Ctx& cx, const Value* a, int) { return make_real(cx, std::exp(as_real(cx, a[0]))); }

double checked_log(Ctx& cx, Value v) {
  double x = as_real(cx, v);
  if (x == 0) division_by_zero(cx);
  if (x < 0) signal_error(cx, cx.rt.sym.arithmetic_error, "log of a negative number");
  return std::log(x);
}
Value log_(Ctx& cx, const Value* a, int n) {
  double l = checked_log(cx, a[0]);
  if (n == 1) return make_real(cx, l);
  double lb = checked_log(cx, a[1]);
  if (lb == 0) division_by_zero(cx);
  return make_real(cx, l / lb);
}

template <double (*F)(double)>
Value unary_float(Ctx& cx, const Value* a, int) {
  return make_real(cx, F(as_real(cx, a[0])));
}
double c_sin(double x) { return std::sin(x); }
double c_cos(double x) { return std::cos(x); }
double c_tan(double x) { return std::tan(x); }

Value inverse_trig(Ctx& cx, Value v, double (*f)(double)) {
  double x = as_real(cx, v);
  if (x < -1 || x > 1) signal_error(cx, cx.rt.sym.arithmetic_error, "argument outside [-1, 1]");
  return make_real(cx, f(x));
}
Value asin_(Ctx& cx, const Value* a, int) {
  return inverse_trig(cx, a[0], [](double x) { return std::asin(x); });
}
Value acos_(Ctx& cx, const Value* a, int) {
  return inverse_trig(cx, a[0], [](double x) { return std::acos(x); });
}
Value atan_(Ctx& cx, const Value* a, int n) {
  if (n == 1) return make_real(cx, std::atan(as_real(cx, a[0])));
  return make_real(cx, std::atan2(as_real(cx, a[0]), as_real(cx, a[1])));
}

Value float_(Ctx& cx, const Value* a, int n) {
  if (n == 2 && !is_float(a[1])) type_error(cx, a[1], "a float");
  if (is_float(a[0])) return a[0];
  return make_real(cx, as_real(cx, a[0]));
}

Value zerop(Ctx& cx, const Value* a, int) { return boolean(cx, as_real(cx, a[0]) == 0.0); }
Value plusp(Ctx& cx, const Value* a, int) { return boolean(cx, as_real(cx, a[0]) > 0.0); }
Value minusp(Ctx& cx, const Value* a, int) { return boolean(cx, as_real(cx, a[0]) < 0.0); }
Value evenp(Ctx& cx, const Value* a, int) { return boolean(cx, (as_fixnum(cx, a[0]) & 1) == 0); }
Value oddp(Ctx& cx, const Value* a, int) { return boolean(cx, (as_fixnum(cx, a[0]) & 1) != 0); }

Value signum_(Ctx& cx, const Value* a, int) {
  if (a[0].is_fixnum()) {
    int64_t x = a[0].as_fixnum();
    return Value::fixnum((x > 0) - (x < 0));
  }
  double x = as_real(cx, a[0]);
  if (x == 0 || std::isnan(x)) return a[0];
  return make_real(cx, x > 0 ? 1.0 : -1.0);
}

Value ash_(Ctx& cx, const Value* a, int) {
  int64_t x = as_fixnum(cx, a[0]), s = as_fixnum(cx, a[1]);
  if (s <= 0) return Value::fixnum(s <= -63 ? (x < 0 ? -1 : 0) : x >> -s);
  if (x == 0) return a[0];
  if (s >= 62) overflow(cx);
  int64_t r = static_cast<int64_t>(static_cast<uint64_t>(x) << s);
  if ((r >> s) != x) overflow(cx);
  return fixnum(cx, r);
}
template <int Op>
Value logop(Ctx& cx, const Value* a, int n) {
  int64_t acc = Op == 0 ? -1 : 0;
  for (int i = 0; i < n; ++i) {
    int64_t x = as_fixnum(cx, a[i]);
    acc = Op == 0 ? (acc & x) : Op == 1 ? (acc | x) : (acc ^ x);
  }
  return Value::fixnum(acc);
}
Value lognot_(Ctx& cx, const Value* a, int) { return Value::fixnum(~as_fixnum(cx, a[0])); }

// --- random: xoshiro256** in a Foreign object held by the special *random-state*, so every
// Runtime starts from the same seed and runs are reproducible.
struct RandomState {
  uint64_t s[4];
  void seed(uint64_t x) {
    for (uint64_t& w : s) {  // splitmix64, to spread a small seed over the whole state
      x += 0x9e3779b97f4a7c15ULL;
      uint64_t z = x;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      w = z ^ (z >> 31);
    }
  }
  uint64_t next() {
    uint64_t result = std::rotl(s[1] * 5, 7) * 9;
    uint64_t t1 = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t1;
    s[3] = std::rotl(s[3], 45);
    return result;
  }
};
constexpr uint64_t kDefaultSeed = 20090101;

const ForeignClass kRandomStateClass = {"random-state", [](void*, Marker&) {},
                                        [](void* data) { delete static_cast<RandomState*>(data); }};

Value make_state(Runtime& rt, const RandomState& from) {
  return rt.make_foreign(&kRandomStateClass, new RandomState(from));
}
bool is_state(Value v) { return v.is(Type::Foreign) && v.as<Foreign>()->cls == &kRandomStateClass; }
RandomState& state_of(Ctx& cx, Value v) {
  if (!is_state(v)) type_error(cx, v, "a random-state");
  return *static_cast<RandomState*>(v.as<Foreign>()->data);
}

Value random_(Ctx& cx, const Value* a, int n) {
  Value state = n > 1 ? a[1] : cx.symbol_value(cx.rt.intern("*random-state*"));
  RandomState& rs = state_of(cx, state);
  if (a[0].is_fixnum() && a[0].as_fixnum() > 0) {
    uint64_t limit = static_cast<uint64_t>(a[0].as_fixnum());
    uint64_t threshold = -limit % limit;  // rejection removes the modulo bias
    for (;;) {
      uint64_t x = rs.next();
      if (x >= threshold) return Value::fixnum(static_cast<int64_t>(x % limit));
    }
  }
  if (is_float(a[0]) && float_of(a[0]) > 0) {
    double unit = static_cast<double>(rs.next() >> 11) * 0x1p-53;
    return make_real(cx, unit * float_of(a[0]));
  }
  type_error(cx, a[0], "a positive number");
}
Value make_random_state_(Ctx& cx, const Value* a, int n) {
  Value arg = n > 0 ? a[0] : Value::nil();
  RandomState rs;
  if (arg.is_nil()) {
    rs = state_of(cx, cx.symbol_value(cx.rt.intern("*random-state*")));
  } else if (arg.is_fixnum()) {
    rs.seed(static_cast<uint64_t>(arg.as_fixnum()));
  } else if (arg == t(cx)) {
    // A fresh but still reproducible state: derived from the current one.
    RandomState& cur = state_of(cx, cx.symbol_value(cx.rt.intern("*random-state*")));
    rs.seed(cur.next());
  } else {
    rs = state_of(cx, arg);
  }
  return make_state(cx.rt, rs);
}
Value random_state_p(Ctx& cx, const Value* a, int) { return boolean(cx, is_state(a[0])); }

// --- parse-integer
int digit_value(unsigned char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'z') return c - 'a' + 10;
  if (c >= 'A' && c <= 'Z') return c - 'A' + 10;
  return 99;
}
bool is_space(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

Value parse_integer(Ctx& cx, const Value* a, int n) {
  const std::string& s = as_string(cx, a[0])->data;
  Keywords kw(cx, a, n, 1, {Kw::Start, Kw::End, Kw::Radix, Kw::JunkAllowed});
  Bounds b = resolve_bounds(cx, kw.get(Kw::Start), kw.get(Kw::End), s.size());
  int64_t radix = kw.has(Kw::Radix) ? as_fixnum(cx, kw.get(Kw::Radix)) : 10;
  if (radix < 2 || radix > 36) type_error(cx, kw.get(Kw::Radix), "a radix between 2 and 36");
  bool junk_allowed = kw.get(Kw::JunkAllowed).truthy();
  size_t i = b.start;
  while (i < b.end && is_space(s[i])) ++i;
  bool negative = false;
  if (i < b.end && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  size_t digits_start = i;
  int64_t value = 0;
  for (; i < b.end; ++i) {
    int d = digit_value(s[i]);
    if (d >= radix) break;
    if (__builtin_mul_overflow(value, radix, &value) ||
        __builtin_add_overflow(value, negative ? -d : d, &value) || !fits_fixnum(value)) {
      overflow(cx);
    }
  }
  bool any = i > digits_start;
  size_t end = i;
  while (i < b.end && is_space(s[i])) ++i;
  Value result = any ? Value::fixnum(value) : Value::nil();
  if (!junk_allowed && (!any || i < b.end)) {
    signal_error(cx, cx.rt.sym.parse_error,
                 "not an integer: \"" + s.substr(b.start, b.end - b.start) + "\"");
  }
  cx.mv[0] = result;
  cx.mv[1] = Value::fixnum(static_cast<int64_t>(junk_allowed ? end : i));
  cx.mv_count = 2;
  return result;
}

}  // namespace

void register_numbers(Runtime& rt) {
  rt.define_native("+", plus, Arity::at_least(0), "Sum of the numbers; 0 with none.");
  rt.define_native("-", minus, Arity::at_least(1), "Difference, or negation with one argument.");
  rt.define_native("*", times, Arity::at_least(0), "Product of the numbers; 1 with none.");
  rt.define_native("/", divide, Arity::at_least(1),
                   "Quotient: an integer when exact, else a float; reciprocal with one argument.");
  rt.define_native("=", num_eq, Arity::at_least(1), "True when all numbers are equal.");
  rt.define_native("/=", num_ne, Arity::at_least(1), "True when no two numbers are equal.");
  rt.define_native("<", num_lt, Arity::at_least(1), "True when the numbers strictly increase.");
  rt.define_native(">", num_gt, Arity::at_least(1), "True when the numbers strictly decrease.");
  rt.define_native("<=", num_le, Arity::at_least(1), "True when the numbers never decrease.");
  rt.define_native(">=", num_ge, Arity::at_least(1), "True when the numbers never increase.");
  rt.define_native("1+", one_plus, 1, "The number plus one.");
  rt.define_native("1-", one_minus, 1, "The number minus one.");
  rt.define_native("abs", abs_, 1, "Absolute value.");
  rt.define_native("max", max_, Arity::at_least(1), "The greatest argument.");
  rt.define_native("min", min_, Arity::at_least(1), "The least argument.");
  rt.define_native("floor", floor_, Arity(1, 2),
                   "Quotient rounded toward negative infinity, and remainder (2 values).");
  rt.define_native("ceiling", ceiling_, Arity(1, 2),
                   "Quotient rounded toward positive infinity, and remainder (2 values).");
  rt.define_native("truncate", truncate_, Arity(1, 2),
                   "Quotient rounded toward zero, and remainder (2 values).");
  rt.define_native("round", round_, Arity(1, 2),
                   "Quotient rounded to the nearest integer (ties to even), and remainder.");
  rt.define_native("mod", mod_, 2, "Remainder of floor: has the sign of the divisor.");
  rt.define_native("rem", rem_, 2, "Remainder of truncate: has the sign of the dividend.");
  rt.define_native("gcd", gcd_, Arity::at_least(0), "Greatest common divisor of integers.");
  rt.define_native("lcm", lcm_, Arity::at_least(0), "Least common multiple of integers.");
  rt.define_native("expt", expt_, 2, "BASE raised to POWER; exact for integer powers >= 0.");
  rt.define_native("sqrt", sqrt_, 1, "Square root, as a float.");
  rt.define_native("isqrt", isqrt_, 1, "Greatest integer whose square is <= the argument.");
  rt.define_native("exp", exp_, 1, "e raised to the number.");
  rt.define_native("log", log_, Arity(1, 2), "Natural logarithm, or to the given base.");
  rt.define_native("sin", unary_float<c_sin>, 1, "Sine (radians).");
  rt.define_native("cos", unary_float<c_cos>, 1, "Cosine (radians).");
  rt.define_native("tan", unary_float<c_tan>, 1, "Tangent (radians).");
  rt.define_native("asin", asin_, 1, "Arc sine.");
  rt.define_native("acos", acos_, 1, "Arc cosine.");
  rt.define_native("atan", atan_, Arity(1, 2), "Arc tangent; of Y/X with two arguments.");
  rt.define_native("float", float_, Arity(1, 2), "The number as a float.");
  rt.define_native("zerop", zerop, 1, "True when the number is zero.");
  rt.define_native("plusp", plusp, 1, "True when the number is positive.");
  rt.define_native("minusp", minusp, 1, "True when the number is negative.");
  rt.define_native("evenp", evenp, 1, "True when the integer is even.");
  rt.define_native("oddp", oddp, 1, "True when the integer is odd.");
  rt.define_native("signum", signum_, 1, "-1, 0 or 1 (as floats for a float) by sign.");
  rt.define_native("ash", ash_, 2, "Arithmetic shift left by COUNT bits (right when negative).");
  rt.define_native("logand", logop<0>, Arity::at_least(0), "Bitwise and of integers.");
  rt.define_native("logior", logop<1>, Arity::at_least(0), "Bitwise inclusive or of integers.");
  rt.define_native("logxor", logop<2>, Arity::at_least(0), "Bitwise exclusive or of integers.");
  rt.define_native("lognot", lognot_, 1, "Bitwise complement of an integer.");
  rt.define_native("random", random_, Arity(1, 2),
                   "A pseudo-random number in [0, LIMIT), of LIMIT's type, from *random-state*.");
  rt.define_native("make-random-state", make_random_state_, Arity(0, 1),
                   "A copy of a random state (nil: the current one), a fresh one (t), or one "
                   "seeded by an integer.");
  rt.define_native("random-state-p", random_state_p, 1, "True for a random state.");
  rt.define_native("parse-integer", parse_integer, Arity::at_least(1),
                   "Parses an integer from a string (:start :end :radix :junk-allowed); returns "
                   "it and the index where parsing stopped.");
  RandomState seed;
  seed.seed(kDefaultSeed);
  rt.define_special("*random-state*", make_state(rt, seed));
  rt.define_global("most-positive-fixnum", Value::fixnum(kFixnumMax));
  rt.define_global("most-negative-fixnum", Value::fixnum(kFixnumMin));
  rt.define_global("pi", rt.make_float(3.14159265358979323846));
}

}  // namespace arplan
