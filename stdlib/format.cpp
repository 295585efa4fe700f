// format: the control-string interpreter. Each call parses its control string once into
// directives, with every bracket matched to its partner, then runs them over the arguments.
// Arguments taken from lists (~{ ~?) go on the value stack, so a ~a that calls back into Lisp
// (a condition's report function) cannot lose them to the collector.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "runtime/printer.hpp"
#include "stdlib/streams.hpp"

namespace arplan {

namespace {

constexpr int kMaxParams = 7;

struct Param {
  enum Kind : uint8_t { None, Int, Char, Arg, Count } kind = None;  // Arg is v, Count is #
  int64_t value = 0;
};

struct Directive {
  char ch = 0;  // lower-cased directive character; 0 for literal text
  bool colon = false, at = false;
  uint8_t nparams = 0;
  Param params[kMaxParams];
  size_t start = 0, end = 0;  // literal text, or the directive's own characters
  size_t partner = 0;         // brackets: the index of the matching directive
};

// Parameters after v and # have taken their values.
struct Params {
  Param p[kMaxParams];
  int64_t num(int i, int64_t fallback) const {
    return p[i].kind == Param::Int ? p[i].value : fallback;
  }
  bool has(int i) const { return p[i].kind != Param::None; }
  uint32_t chr(int i, uint32_t fallback) const {
    return p[i].kind == Param::Char ? static_cast<uint32_t>(p[i].value) : fallback;
  }
};

struct ArgList {
  const Value* items;
  size_t n, pos = 0;
  size_t remaining() const { return n - pos; }
};

enum class Flow { Normal, Exit, ExitAll };  // ~^ leaves the innermost iteration, or format

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }
char upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }
bool is_alnum(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

std::string fixed_digits(double ax, int64_t decimals) {
  int d = static_cast<int>(std::min<int64_t>(decimals, 400));
  int n = std::snprintf(nullptr, 0, "%.*f", d, ax);
  std::string s(static_cast<size_t>(n), '\0');
  std::snprintf(s.data(), s.size() + 1, "%.*f", d, ax);
  if (d == 0) s += '.';
  return s;
}

// The shortest digits that read back as ax, in plain positional notation.
std::string shortest_fixed(double ax) {
  char buf[400];
  auto r = std::to_chars(buf, buf + sizeof buf, ax, std::chars_format::fixed);
  std::string s(buf, r.ptr);
  if (s.find('.') == std::string::npos) s += ".0";
  return s;
}

const char* const kOnes[] = {"zero",    "one",     "two",       "three",    "four",
                             "five",    "six",     "seven",     "eight",    "nine",
                             "ten",     "eleven",  "twelve",    "thirteen", "fourteen",
                             "fifteen", "sixteen", "seventeen", "eighteen", "nineteen"};
const char* const kTens[] = {"",      "",      "twenty",  "thirty", "forty",
                             "fifty", "sixty", "seventy", "eighty", "ninety"};
const char* const kScales[] = {"",          " thousand",    " million",    " billion",
                               " trillion", " quadrillion", " quintillion"};

void cardinal_below_1000(std::string& out, int n) {
  if (n >= 100) {
    out += kOnes[n / 100];
    out += " hundred";
    if (n % 100) out += ' ';
    n %= 100;
  }
  if (n >= 20) {
    out += kTens[n / 10];
    if (n % 10) out += std::string("-") + kOnes[n % 10];
  } else if (n > 0) {
    out += kOnes[n];
  }
}

void cardinal(std::string& out, int64_t n) {
  if (n == 0) {
    out += "zero";
    return;
  }
  if (n < 0) out += "negative ";
  uint64_t m = n < 0 ? static_cast<uint64_t>(-(n + 1)) + 1 : static_cast<uint64_t>(n);
  int groups[7] = {}, count = 0;
  for (; m > 0; m /= 1000) groups[count++] = static_cast<int>(m % 1000);
  bool first = true;
  for (int g = count - 1; g >= 0; g--) {
    if (!groups[g]) continue;
    if (!first) out += ' ';
    first = false;
    cardinal_below_1000(out, groups[g]);
    out += kScales[g];
  }
}

void ordinal(std::string& out, int64_t n) {
  std::string words;
  cardinal(words, n);
  size_t cut = words.find_last_of(" -");
  cut = cut == std::string::npos ? 0 : cut + 1;
  std::string last = words.substr(cut);
  words.resize(cut);
  static const char* const kIrregular[][2] = {
      {"one", "first"},    {"two", "second"}, {"three", "third"},   {"five", "fifth"},
      {"eight", "eighth"}, {"nine", "ninth"}, {"twelve", "twelfth"}};
  for (const auto& pair : kIrregular)
    if (last == pair[0]) {
      out += words + pair[1];
      return;
    }
  if (last.back() == 'y') last = last.substr(0, last.size() - 1) + "ie";
  out += words + last + "th";
}

void roman(std::string& out, int64_t n, bool old_style) {
  static const std::pair<int, const char*> kNew[] = {
      {1000, "M"}, {900, "CM"}, {500, "D"}, {400, "CD"}, {100, "C"}, {90, "XC"}, {50, "L"},
      {40, "XL"},  {10, "X"},   {9, "IX"},  {5, "V"},    {4, "IV"},  {1, "I"}};
  static const std::pair<int, const char*> kOld[] = {{1000, "M"}, {500, "D"}, {100, "C"}, {50, "L"},
                                                     {10, "X"},   {5, "V"},   {1, "I"}};
  auto emit = [&](const auto& table) {
    for (const auto& [value, text] : table)
      for (; n >= value; n -= value) out += text;
  };
  if (old_style)
    emit(kOld);
  else
    emit(kNew);
}

class Format {
 public:
  Format(Ctx& cx, std::string& out, std::string_view control, bool line_start, size_t column)
      : cx_(cx), out_(out), ctl_(control), line_start_(line_start), column_(column) {
    parse();
  }

  Flow run_all(ArgList& args) { return run(0, dirs_.size(), args); }

 private:
  [[noreturn]] void fail(const Directive& d, const std::string& what) {
    simple_error(cx_, "format: " + what + " at " + ctl_.substr(d.start, d.end - d.start) +
                          " (index " + std::to_string(d.start) + ") in control string \"" + ctl_ +
                          "\"");
  }
  [[noreturn]] void fail_at(size_t pos, const std::string& what) {
    Directive d;
    d.start = pos;
    d.end = std::min(pos + 1, ctl_.size());
    fail(d, what);
  }

  void parse();
  size_t parse_directive(size_t tilde, std::vector<size_t>& open);
  Flow run(size_t from, size_t to, ArgList& args);
  Flow execute(size_t i, ArgList& args, size_t* next);

  Value next_arg(const Directive& d, ArgList& args) {
    if (args.remaining() == 0) fail(d, "no argument left");
    return args.items[args.pos++];
  }
  Params resolve(const Directive& d, ArgList& args);
  // Pushes a list's elements on the value stack; the caller's StackMark pops them.
  ArgList push_list(const Directive& d, Value list);

  bool at_line_start() const { return out_.empty() ? line_start_ : out_.back() == '\n'; }
  size_t column() const {
    size_t nl = out_.rfind('\n');
    return nl == std::string::npos ? column_ + out_.size() : out_.size() - nl - 1;
  }
  void pad(size_t start, int64_t mincol, int64_t colinc, int64_t minpad, uint32_t padchar,
           bool left);

  void print_integer(const Directive& d, const Params& p, int first, Value arg, int radix);
  void print_radix(const Directive& d, const Params& p, Value arg);
  void print_fixed(const Params& p, Value arg, bool plus);
  void print_exponential(const Params& p, Value arg, bool plus);
  void print_money(const Directive& d, const Params& p, Value arg);
  void tabulate(const Directive& d, const Params& p);
  Flow conditional(size_t i, const Params& p, ArgList& args);
  Flow iterate(size_t i, const Params& p, ArgList& args);
  void case_convert(const Directive& d, size_t start);

  Ctx& cx_;
  std::string& out_;
  std::string ctl_;  // a copy: a Lisp callback during ~a could change the caller's string
  bool line_start_;
  size_t column_;
  std::vector<Directive> dirs_;
  ArgList* outer_ = nullptr;  // the list of sublists while running ~:{, for ~:^
};

void Format::parse() {
  std::vector<size_t> open;
  size_t i = 0, n = ctl_.size();
  while (i < n) {
    size_t tilde = ctl_.find('~', i);
    if (tilde == std::string::npos) tilde = n;
    if (tilde > i) {
      Directive lit;
      lit.start = i;
      lit.end = tilde;
      dirs_.push_back(lit);
    }
    if (tilde == n) break;
    i = parse_directive(tilde, open);
  }
  if (!open.empty()) fail(dirs_[open.back()], "no closing directive");
}

// Parses the directive at `tilde`; returns the index just after it.
size_t Format::parse_directive(size_t tilde, std::vector<size_t>& open) {
  size_t j = tilde + 1, n = ctl_.size();
  Directive d;
  d.start = tilde;
  auto is_digit = [&](size_t k) { return k < n && ctl_[k] >= '0' && ctl_[k] <= '9'; };
  for (;;) {
    Param p;
    if (is_digit(j) || ((ctl_[j] == '+' || ctl_[j] == '-') && is_digit(j + 1))) {
      auto r = std::from_chars(ctl_.data() + j + (ctl_[j] == '+'), ctl_.data() + n, p.value);
      if (r.ec != std::errc()) fail_at(tilde, "parameter out of range");
      p.kind = Param::Int;
      j = static_cast<size_t>(r.ptr - ctl_.data());
    } else if (j < n && ctl_[j] == '\'') {
      if (j + 1 >= n) fail_at(tilde, "control string ends inside a directive");
      p.kind = Param::Char;
      p.value = static_cast<unsigned char>(ctl_[j + 1]);
      j += 2;
    } else if (j < n && lower(ctl_[j]) == 'v') {
      p.kind = Param::Arg;
      j++;
    } else if (j < n && ctl_[j] == '#') {
      p.kind = Param::Count;
      j++;
    }
    bool comma = j < n && ctl_[j] == ',';
    if (comma || p.kind != Param::None) {
      if (d.nparams == kMaxParams) fail_at(tilde, "too many parameters");
      d.params[d.nparams++] = p;
    }
    if (!comma) break;
    j++;
  }
  for (; j < n && (ctl_[j] == ':' || ctl_[j] == '@'); j++) (ctl_[j] == ':' ? d.colon : d.at) = true;
  if (j >= n) fail_at(tilde, "control string ends inside a directive");
  d.ch = lower(ctl_[j++]);
  d.end = j;
  if (d.ch == '\n') {
    // ~ at a line end joins lines: drop the newline (kept with @) and, unless :, the
    // indentation after it.
    if (d.at) {
      Directive lit;
      lit.start = j - 1;
      lit.end = j;
      dirs_.push_back(lit);
    }
    if (!d.colon)
      while (j < n && (ctl_[j] == ' ' || ctl_[j] == '\t')) j++;
    return j;
  }
  size_t index = dirs_.size();
  static const char kOpen[] = "[{(", kClose[] = "]})";
  if (d.ch == '<' || d.ch == '>') fail(d, "justification (~< ~>) is not supported");
  if (const char* c = std::strchr(kClose, d.ch); c && d.ch) {
    char opener = kOpen[c - kClose];
    if (open.empty() || dirs_[open.back()].ch != opener) fail(d, "no matching opening directive");
    d.partner = open.back();
    dirs_[open.back()].partner = index;
    open.pop_back();
  } else if (d.ch == ';' && (open.empty() || dirs_[open.back()].ch != '[')) {
    fail(d, "~; outside ~[ ~]");
  }
  dirs_.push_back(d);
  if (std::strchr(kOpen, d.ch) && d.ch) open.push_back(index);
  return j;
}

Params Format::resolve(const Directive& d, ArgList& args) {
  Params out;
  for (int i = 0; i < d.nparams; i++) {
    Param p = d.params[i];
    if (p.kind == Param::Count) {
      p = {Param::Int, static_cast<int64_t>(args.remaining())};
    } else if (p.kind == Param::Arg) {
      Value v = next_arg(d, args);
      if (v.is_nil())
        p = {};
      else if (v.is_fixnum())
        p = {Param::Int, v.as_fixnum()};
      else if (v.is_char())
        p = {Param::Char, v.as_char()};
      else
        fail(d, "a v parameter must be an integer or a character, got " + print_to_string(cx_, v));
    }
    out.p[i] = p;
  }
  return out;
}

ArgList Format::push_list(const Directive& d, Value list) {
  if (!list.is_list()) fail(d, "expected a list argument, got " + print_to_string(cx_, list));
  ArgList a{cx_.sp, 0};
  for (; list.is_cons(); list = cdr(list)) {
    cx_.push(car(list));
    a.n++;
  }
  if (!list.is_nil()) fail(d, "expected a proper list argument");
  return a;
}

void Format::pad(size_t start, int64_t mincol, int64_t colinc, int64_t minpad, uint32_t padchar,
                 bool left) {
  size_t len = 0;  // in characters, not UTF-8 bytes
  for (size_t i = start; i < out_.size(); i++)
    len += (static_cast<unsigned char>(out_[i]) & 0xC0) != 0x80;
  int64_t padding = std::clamp<int64_t>(minpad, 0, 1'000'000);
  colinc = std::clamp<int64_t>(colinc, 1, 1'000'000);
  if (mincol > 1'000'000) mincol = 1'000'000;  // a typo'd width must not exhaust memory
  while (static_cast<int64_t>(len) + padding < mincol) padding += colinc;
  padding = std::min<int64_t>(padding, 1'000'000);
  if (padding == 0) return;
  std::string fill;
  for (int64_t i = 0; i < padding; i++) put_character(fill, padchar);
  out_.insert(left ? start : out_.size(), fill);
}

Flow Format::run(size_t from, size_t to, ArgList& args) {
  for (size_t i = from; i < to;) {
    const Directive& d = dirs_[i];
    if (d.ch == 0) {
      out_.append(ctl_, d.start, d.end - d.start);
      i++;
      continue;
    }
    Flow f = execute(i, args, &i);
    if (f != Flow::Normal) return f;
  }
  return Flow::Normal;
}

Flow Format::execute(size_t i, ArgList& args, size_t* next) {
  const Directive& d = dirs_[i];
  *next = i + 1;
  Params p = resolve(d, args);
  switch (d.ch) {
    case 'a':
    case 's':
    case 'w': {
      Value arg = next_arg(d, args);
      size_t start = out_.size();
      if (d.colon && arg.is_nil())
        out_ += "()";
      else
        print_value(cx_, out_, arg, d.ch != 'a');
      pad(start, p.num(0, 0), p.num(1, 1), p.num(2, 0), p.chr(3, ' '), d.at);
      return Flow::Normal;
    }
    case 'd':
      print_integer(d, p, 0, next_arg(d, args), 10);
      return Flow::Normal;
    case 'b':
      print_integer(d, p, 0, next_arg(d, args), 2);
      return Flow::Normal;
    case 'o':
      print_integer(d, p, 0, next_arg(d, args), 8);
      return Flow::Normal;
    case 'x':
      print_integer(d, p, 0, next_arg(d, args), 16);
      return Flow::Normal;
    case 'r':
      print_radix(d, p, next_arg(d, args));
      return Flow::Normal;
    case 'f':
      print_fixed(p, next_arg(d, args), d.at);
      return Flow::Normal;
    case 'e':
      print_exponential(p, next_arg(d, args), d.at);
      return Flow::Normal;
    case 'g': {
      Value arg = next_arg(d, args);
      double ax = arg.is_number() ? std::fabs(as_double(cx_, arg)) : 1.0;
      if (ax == 0 || (ax >= 0.1 && ax < 1e7) || !std::isfinite(ax))
        print_fixed(p, arg, d.at);
      else
        print_exponential(p, arg, d.at);
      return Flow::Normal;
    }
    case '$':
      print_money(d, p, next_arg(d, args));
      return Flow::Normal;
    case '%':
    case '|':
    case '~':
      out_.append(static_cast<size_t>(std::clamp<int64_t>(p.num(0, 1), 0, 1'000'000)),
                  d.ch == '%'   ? '\n'
                  : d.ch == '|' ? '\f'
                                : '~');
      return Flow::Normal;
    case '&': {
      int64_t n = std::clamp<int64_t>(p.num(0, 1), 0, 1'000'000);
      if (n > 0 && !at_line_start()) out_ += '\n';
      if (n > 1) out_.append(static_cast<size_t>(n - 1), '\n');
      return Flow::Normal;
    }
    case 'c': {
      Value arg = next_arg(d, args);
      if (!arg.is_char()) type_error(cx_, arg, "a character (for ~c)");
      if (d.at) {
        print_value(cx_, out_, arg, true);
      } else if (d.colon) {
        std::string named = print_to_string(cx_, arg, true);
        out_.append(named, 2);  // without the #\ prefix
      } else {
        put_character(out_, arg.as_char());
      }
      return Flow::Normal;
    }
    case 'p': {
      if (d.colon) {
        if (args.pos == 0) fail(d, "no previous argument to back up to");
        args.pos--;
      }
      bool plural = next_arg(d, args) != Value::fixnum(1);
      out_ += d.at ? (plural ? "ies" : "y") : (plural ? "s" : "");
      return Flow::Normal;
    }
    case '*': {
      if (d.at) {
        int64_t n = p.num(0, 0);
        if (n < 0 || static_cast<size_t>(n) > args.n) fail(d, "argument index out of range");
        args.pos = static_cast<size_t>(n);
      } else {
        int64_t n = std::clamp<int64_t>(p.num(0, 1), 0, static_cast<int64_t>(args.n) + 1);
        int64_t to = static_cast<int64_t>(args.pos) + (d.colon ? -n : n);
        if (to < 0 || to > static_cast<int64_t>(args.n)) fail(d, "no argument left to skip to");
        args.pos = static_cast<size_t>(to);
      }
      return Flow::Normal;
    }
    case 't':
      tabulate(d, p);
      return Flow::Normal;
    case '?': {
      Value control = next_arg(d, args);
      if (!control.is(Type::String)) type_error(cx_, control, "a format control string");
      cx_.check_c_stack();
      Format sub(cx_, out_, control.as<String>()->data, line_start_, column_);
      if (d.at) {
        sub.run_all(args);
      } else {
        StackMark mark(cx_);
        ArgList sub_args = push_list(d, next_arg(d, args));
        sub.run_all(sub_args);
      }
      return Flow::Normal;
    }
    case '(': {
      size_t start = out_.size();
      Flow f = run(i + 1, d.partner, args);
      case_convert(d, start);
      *next = d.partner + 1;
      return f;
    }
    case '[': {
      *next = d.partner + 1;
      return conditional(i, p, args);
    }
    case '{': {
      *next = d.partner + 1;
      return iterate(i, p, args);
    }
    case '^': {
      bool stop;
      if (!p.has(0))
        stop = (d.colon && outer_ ? outer_->remaining() : args.remaining()) == 0;
      else if (!p.has(1))
        stop = p.num(0, 0) == 0;
      else if (!p.has(2))
        stop = p.num(0, 0) == p.num(1, 0);
      else
        stop = p.num(0, 0) <= p.num(1, 0) && p.num(1, 0) <= p.num(2, 0);
      if (!stop) return Flow::Normal;
      return d.colon ? Flow::ExitAll : Flow::Exit;
    }
    default:
      fail(d, "unknown directive");
  }
}

void Format::print_integer(const Directive& d, const Params& p, int first, Value arg, int radix) {
  int64_t mincol = p.num(first, 0);
  uint32_t padchar = p.chr(first + 1, ' ');
  size_t start = out_.size();
  if (!arg.is_fixnum()) {
    print_value(cx_, out_, arg, false);  // CL prints a non-integer as ~a would
    pad(start, mincol, 1, 0, padchar, true);
    return;
  }
  int64_t n = arg.as_fixnum();
  char buf[72];
  auto r = std::to_chars(buf, buf + sizeof buf, n < 0 ? -n : n, radix);
  std::string digits(buf, r.ptr);
  for (char& c : digits) c = upper(c);
  if (d.colon) {
    uint32_t comma = p.chr(first + 2, ',');
    int64_t interval = std::max<int64_t>(p.num(first + 3, 3), 1);
    std::string grouped;
    for (size_t k = 0; k < digits.size(); k++) {
      size_t left = digits.size() - k;
      if (k > 0 && static_cast<int64_t>(left) % interval == 0) put_character(grouped, comma);
      grouped += digits[k];
    }
    digits = grouped;
  }
  if (n < 0)
    out_ += '-';
  else if (d.at)
    out_ += '+';
  out_ += digits;
  pad(start, mincol, 1, 0, padchar, true);
}

void Format::print_radix(const Directive& d, const Params& p, Value arg) {
  if (p.has(0)) {
    int64_t radix = p.num(0, 10);
    if (radix < 2 || radix > 36) fail(d, "radix must be between 2 and 36");
    print_integer(d, p, 1, arg, static_cast<int>(radix));
    return;
  }
  if (!arg.is_fixnum()) type_error(cx_, arg, "an integer (for ~r)");
  int64_t n = arg.as_fixnum();
  if (d.at) {
    if (n < 1 || n > (d.colon ? 4999 : 3999)) fail(d, "number out of range for Roman numerals");
    roman(out_, n, d.colon);
  } else if (d.colon) {
    ordinal(out_, n);
  } else {
    cardinal(out_, n);
  }
}

// ~w,d,k,overflowchar,padcharF
void Format::print_fixed(const Params& p, Value arg, bool plus) {
  int64_t w = p.num(0, -1), decimals = p.num(1, -1), k = p.num(2, 0);
  size_t start = out_.size();
  if (!arg.is_number() || !std::isfinite(as_double(cx_, arg))) {
    print_value(cx_, out_, arg, false);
    pad(start, w, 1, 0, ' ', true);
    return;
  }
  double x = as_double(cx_, arg) * (k ? std::pow(10.0, static_cast<double>(k)) : 1.0);
  bool negative = std::signbit(x);
  double ax = std::fabs(x);
  size_t sign = (negative || plus) ? 1 : 0;
  std::string s;
  if (decimals >= 0) {
    s = fixed_digits(ax, decimals);
  } else {
    s = shortest_fixed(ax);
    if (w >= 0 && static_cast<int64_t>(s.size() + sign) > w) {
      // Round to fit the width, keeping the integer part whole.
      int64_t int_len = static_cast<int64_t>(s.find('.'));
      s = fixed_digits(ax, std::max<int64_t>(w - static_cast<int64_t>(sign) - int_len - 1, 0));
    }
  }
  if (w >= 0 && static_cast<int64_t>(s.size() + sign) > w && p.has(3)) {
    out_.append(static_cast<size_t>(w), static_cast<char>(p.chr(3, '*')));
    return;
  }
  if (negative)
    out_ += '-';
  else if (plus)
    out_ += '+';
  out_ += s;
  pad(start, w, 1, 0, p.chr(4, ' '), true);
}

// ~w,d,e,k,overflowchar,padchar,exptcharE
void Format::print_exponential(const Params& p, Value arg, bool plus) {
  int64_t w = p.num(0, -1), decimals = p.num(1, -1), exp_digits = p.num(2, 1);
  size_t start = out_.size();
  if (!arg.is_number() || !std::isfinite(as_double(cx_, arg))) {
    print_value(cx_, out_, arg, false);
    pad(start, w, 1, 0, ' ', true);
    return;
  }
  double x = as_double(cx_, arg);
  double ax = std::fabs(x);
  char buf[512];
  std::string_view sci;
  if (decimals >= 0) {
    int n = std::snprintf(buf, sizeof buf, "%.*e",
                          static_cast<int>(std::min<int64_t>(decimals, 400)), ax);
    sci = std::string_view(buf, static_cast<size_t>(n));
  } else {
    auto r = std::to_chars(buf, buf + sizeof buf, ax, std::chars_format::scientific);
    sci = std::string_view(buf, static_cast<size_t>(r.ptr - buf));
  }
  size_t e = sci.find('e');
  std::string mantissa(sci.substr(0, e));
  if (mantissa.find('.') == std::string::npos) mantissa += decimals == 0 ? "." : ".0";
  int exponent = std::atoi(std::string(sci.substr(e + 1)).c_str());
  std::string exp = std::to_string(exponent < 0 ? -exponent : exponent);
  if (static_cast<int64_t>(exp.size()) < exp_digits)
    exp.insert(0, static_cast<size_t>(std::min<int64_t>(exp_digits, 400)) - exp.size(), '0');
  if (std::signbit(x))
    out_ += '-';
  else if (plus)
    out_ += '+';
  out_ += mantissa;
  out_ += static_cast<char>(p.chr(6, 'e'));
  out_ += exponent < 0 ? '-' : '+';
  out_ += exp;
  if (w >= 0 && static_cast<int64_t>(out_.size() - start) > w && p.has(4)) {
    out_.resize(start);
    out_.append(static_cast<size_t>(w), static_cast<char>(p.chr(4, '*')));
    return;
  }
  pad(start, w, 1, 0, p.chr(5, ' '), true);
}

// ~d,n,w,padchar$: fixed with d (2) decimals and at least n (1) integer digits.
void Format::print_money(const Directive& d, const Params& p, Value arg) {
  if (!arg.is_number()) {
    size_t start = out_.size();
    print_value(cx_, out_, arg, false);
    pad(start, p.num(2, 0), 1, 0, ' ', true);
    return;
  }
  double x = as_double(cx_, arg);
  std::string s = fixed_digits(std::fabs(x), p.num(0, 2));
  size_t int_len = s.find('.');
  int64_t min_int = std::clamp<int64_t>(p.num(1, 1), 0, 100);
  if (static_cast<int64_t>(int_len) < min_int)
    s.insert(0, static_cast<size_t>(min_int) - int_len, '0');
  std::string sign = std::signbit(x) ? "-" : d.at ? "+" : "";
  int64_t width = p.num(2, 0);
  std::string fill;
  for (int64_t k = static_cast<int64_t>(sign.size() + s.size());
       k < std::min<int64_t>(width, 1'000'000); k++)
    put_character(fill, p.chr(3, ' '));
  // With : the sign goes before the padding, otherwise right before the digits.
  out_ += d.colon ? sign + fill + s : fill + sign + s;
}

void Format::tabulate(const Directive& d, const Params& p) {
  int64_t colnum = p.num(0, 1), colinc = p.num(1, 1);
  int64_t cur = static_cast<int64_t>(column()), spaces;
  if (d.at)
    spaces = colinc > 0 ? ((cur + colnum + colinc - 1) / colinc) * colinc - cur : colnum;
  else if (cur < colnum)
    spaces = colnum - cur;
  else
    spaces = colinc > 0 ? colinc - (cur - colnum) % colinc : 0;
  out_.append(static_cast<size_t>(std::clamp<int64_t>(spaces, 0, 1'000'000)), ' ');
}

Flow Format::conditional(size_t i, const Params& p, ArgList& args) {
  const Directive& d = dirs_[i];
  std::vector<size_t> seps;
  for (size_t j = i + 1; j < d.partner; j++) {
    if (dirs_[j].ch && std::strchr("[{(", dirs_[j].ch))
      j = dirs_[j].partner;
    else if (dirs_[j].ch == ';')
      seps.push_back(j);
  }
  size_t clauses = seps.size() + 1;
  auto run_clause = [&](size_t k) {
    size_t from = k == 0 ? i + 1 : seps[k - 1] + 1;
    size_t to = k < seps.size() ? seps[k] : d.partner;
    return run(from, to, args);
  };
  if (d.at) {
    if (clauses != 1) fail(d, "~@[ takes exactly one clause");
    if (!next_arg(d, args).truthy()) return Flow::Normal;
    args.pos--;  // the clause sees the argument it tested
    return run_clause(0);
  }
  if (d.colon) {
    if (clauses != 2) fail(d, "~:[ takes exactly two clauses");
    return run_clause(next_arg(d, args).truthy() ? 1 : 0);
  }
  int64_t index;
  if (p.has(0)) {
    index = p.num(0, 0);
  } else {
    Value arg = next_arg(d, args);
    if (!arg.is_fixnum()) type_error(cx_, arg, "an integer (for ~[)");
    index = arg.as_fixnum();
  }
  bool has_default = !seps.empty() && dirs_[seps.back()].colon;
  size_t plain = has_default ? clauses - 1 : clauses;
  if (index >= 0 && static_cast<size_t>(index) < plain)
    return run_clause(static_cast<size_t>(index));
  return has_default ? run_clause(clauses - 1) : Flow::Normal;
}

Flow Format::iterate(size_t i, const Params& p, ArgList& args) {
  const Directive& d = dirs_[i];
  if (d.partner == i + 1) fail(d, "~{~} with an empty body is not supported");
  bool at_least_once = dirs_[d.partner].colon;
  int64_t max = p.has(0) ? p.num(0, 0) : -1;
  StackMark mark(cx_);
  ArgList own{nullptr, 0};
  if (!d.at) own = push_list(d, next_arg(d, args));
  ArgList& list = d.at ? args : own;
  for (int64_t count = 0; max < 0 || count < max; count++) {
    if (list.remaining() == 0 && !(at_least_once && count == 0)) break;
    if (!d.colon) {
      size_t before = list.pos;
      if (run(i + 1, d.partner, list) != Flow::Normal) break;
      // A body that takes no arguments would loop forever; CL leaves that undefined.
      if (list.pos == before && max < 0) break;
      continue;
    }
    Value sublist = list.remaining() ? list.items[list.pos++] : Value::nil();
    StackMark step_mark(cx_);
    ArgList step = push_list(d, sublist);
    ArgList* saved = outer_;
    outer_ = &list;
    Flow f = run(i + 1, d.partner, step);
    outer_ = saved;
    if (f == Flow::ExitAll) break;
  }
  return Flow::Normal;
}

void Format::case_convert(const Directive& d, size_t start) {
  bool word_start = true, first_word = true;
  for (size_t k = start; k < out_.size(); k++) {
    char& c = out_[k];
    if (d.colon && d.at) {
      c = upper(c);
    } else if (d.colon || d.at) {
      bool capitalize = word_start && (d.colon || first_word);
      if (is_alnum(c)) {
        c = capitalize ? upper(c) : lower(c);
        if (word_start) first_word = false;
        word_start = false;
      } else {
        word_start = true;
      }
    } else {
      c = lower(c);
    }
  }
}

Value format(Ctx& cx, const Value* args, int nargs) {
  Value dest = args[0];
  if (!args[1].is(Type::String)) type_error(cx, args[1], "a format control string");
  bool to_string = dest.is_nil();
  if (!to_string && dest != Value::object(cx.rt.sym.t) && !dest.is(Type::Stream))
    type_error(cx, dest, "a format destination (nil, t or a stream)");
  std::string out;
  format_into(cx, out, args[1].as<String>()->data, args + 2, nargs - 2,
              to_string || at_line_start(cx, dest), to_string ? 0 : output_column(cx, dest));
  if (to_string) return cx.rt.make_string(out);
  write_string(cx, dest, out);
  return Value::nil();
}

}  // namespace

void format_into(Ctx& cx, std::string& out, std::string_view control, const Value* args, int nargs,
                 bool line_start, size_t column) {
  Format f(cx, out, control, line_start, column);
  ArgList list{args, static_cast<size_t>(nargs)};
  f.run_all(list);
}

void register_format(Runtime& rt) {
  rt.define_native("format", format, Arity::at_least(2),
                   "(format destination control &rest args): destination nil returns a "
                   "string, t writes to *standard-output*, a stream writes to it. Directives: "
                   "~a ~s ~d ~b ~o ~x ~r ~f ~e ~g ~$ ~c ~p ~% ~& ~| ~~ ~t ~* ~? ~( ~) ~[ ~; ~] "
                   "~{ ~} ~^.");
}

}  // namespace arplan
