// The predicate language -> Tree: a recursive-descent parser that emits nodes in postfix order
// and folds constant subexpressions in double as it goes.
//
//   or      := and { "||" and }
//   and     := compare { "&&" compare }
//   compare := sum [ ("<" | "<=" | ">" | ">=") sum ]
//   sum     := product { ("+" | "-") product }
//   product := unary { ("*" | "/") unary }
//   unary   := ("-" | "+" | "!") unary | power
//   power   := primary [ "^" unary ]          (right-associative; -x^2 is -(x^2), as muparser)
//   primary := number | name | name "(" or { "," or } ")" | "(" or ")"

#include <algorithm>
#include <array>
#include <charconv>
#include <numbers>
#include <optional>

#include "expression_tree.hpp"
#include "intervote/error.hpp"

namespace intervote::nlopt::detail {

namespace {

struct FunctionName {
  std::string_view name;
  TreeOp op;
  int arity;  // -1: one or more (read as a chain)
};

// sum and avg are chains of add (avg then divided); they get TreeOp::add as a marker.
constexpr std::array<FunctionName, 27> kFunctions{{
    {"sin", TreeOp::sin, 1},     {"cos", TreeOp::cos, 1},         {"tan", TreeOp::tan, 1},
    {"asin", TreeOp::asin, 1},   {"acos", TreeOp::acos, 1},       {"atan", TreeOp::atan, 1},
    {"sinh", TreeOp::sinh, 1},   {"cosh", TreeOp::cosh, 1},       {"tanh", TreeOp::tanh, 1},
    {"asinh", TreeOp::asinh, 1}, {"acosh", TreeOp::acosh, 1},     {"atanh", TreeOp::atanh, 1},
    {"exp", TreeOp::exp, 1},     {"ln", TreeOp::ln, 1},           {"log", TreeOp::ln, 1},
    {"log2", TreeOp::log2, 1},   {"log10", TreeOp::log10, 1},     {"sqrt", TreeOp::sqrt, 1},
    {"abs", TreeOp::abs, 1},     {"sign", TreeOp::sign, 1},       {"rint", TreeOp::rint, 1},
    {"atan2", TreeOp::atan2, 2}, {"angdiff", TreeOp::angdiff, 2}, {"min", TreeOp::min, -1},
    {"max", TreeOp::max, -1},    {"sum", TreeOp::add, -1},        {"avg", TreeOp::div, -1},
}};

constexpr const char* kNumbers =
    "comparisons can only be combined with && and || (a truth value is not a number)";

bool name_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool name_char(char c) {
  return name_start(c) || (c >= '0' && c <= '9');
}
bool digit(char c) {
  return c >= '0' && c <= '9';
}

std::string component_list(const Domain& d) {
  std::string s;
  for (const Component& c : d.components())
    s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

bool is_truth(TreeOp op) {
  return is_comparison(op) || is_logic(op);
}

class Parser {
 public:
  Parser(const Domain& d, std::string_view text, const std::string& field)
      : d_(d), text_(text), field_(field) {}

  Tree run() {
    skip();
    if (pos_ == text_.size()) fail("empty expression", pos_);
    const std::uint32_t root = disjunction();
    if (pos_ != text_.size()) {
      if (text_[pos_] == ',') fail("one expression expected, not a comma-separated list", pos_);
      fail("unexpected '" + std::string(1, text_[pos_]) + "'", pos_);
    }
    Tree t;
    t.domain = d_;
    t.nodes = std::move(nodes_);
    t.predicate = is_truth(t.nodes[root].op);
    for (const Node& n : t.nodes)
      if (n.op == TreeOp::variable) t.variables.push_back(n.var);
    std::sort(t.variables.begin(), t.variables.end());
    t.variables.erase(std::unique(t.variables.begin(), t.variables.end()), t.variables.end());
    return t;
  }

 private:
  [[noreturn]] void fail(const std::string& what, std::size_t at) const {
    throw InputError(field_, what + " at column " + std::to_string(at + 1));
  }

  void skip() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\n' || text_[pos_] == '\r'))
      ++pos_;
  }
  bool peek(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  bool accept(std::string_view s) {
    if (!peek(s)) return false;
    pos_ += s.size();
    skip();
    return true;
  }

  bool truth(std::uint32_t i) const { return is_truth(nodes_[i].op); }
  void want_number(std::uint32_t i, const char* what = kNumbers) const {
    if (truth(i)) fail(what, nodes_[i].column);
  }
  void want_truth(std::uint32_t i, const char* what) const {
    if (!truth(i)) fail(what, nodes_[i].column);
  }

  std::uint32_t emit(Node n) {
    nodes_.push_back(n);
    return static_cast<std::uint32_t>(nodes_.size() - 1);
  }
  std::uint32_t constant(double v, std::uint32_t column) {
    Node n;
    n.op = TreeOp::constant;
    n.value = v;
    n.column = column;
    n.first = static_cast<std::uint32_t>(nodes_.size());
    return emit(n);
  }
  bool is_constant(std::uint32_t i) const { return nodes_[i].op == TreeOp::constant; }

  // A node over one or two arguments; numeric ones over constants are folded.
  std::uint32_t unary(TreeOp op, std::uint32_t a, std::uint32_t column) {
    if (!is_truth(op) && is_constant(a)) {
      const double v = apply(op, nodes_[a].value, 0.0);
      nodes_.pop_back();
      return constant(v, column);
    }
    Node n;
    n.op = op;
    n.left = a;
    n.right = a;  // unused; a valid index, so that evaluation may read it
    n.first = nodes_[a].first;
    n.column = column;
    return emit(n);
  }
  std::uint32_t binary(TreeOp op, std::uint32_t a, std::uint32_t b, std::uint32_t column) {
    // min and max are not folded: muparser evaluates them at run time as std::min / std::max
    // chains, which skip a NaN in second position, and muparser_value must read them so.
    const bool folds = op != TreeOp::angdiff && op != TreeOp::min && op != TreeOp::max;
    if (!is_truth(op) && folds && is_constant(a) && is_constant(b)) {
      const double v = apply(op, nodes_[a].value, nodes_[b].value);
      nodes_.resize(a);
      return constant(v, column);
    }
    Node n;
    n.op = op;
    n.left = a;
    n.right = b;
    n.first = nodes_[a].first;
    n.column = column;
    return emit(n);
  }

  std::uint32_t column() const { return static_cast<std::uint32_t>(pos_); }

  std::uint32_t disjunction() {
    std::uint32_t a = conjunction();
    for (;;) {
      const std::uint32_t at = column();
      if (!accept("||")) return a;
      const std::uint32_t b = conjunction();
      want_truth(a, "&& and || combine comparisons (e.g. x < 1 && y > 2)");
      want_truth(b, "&& and || combine comparisons (e.g. x < 1 && y > 2)");
      a = binary(TreeOp::logical_or, a, b, at);
    }
  }

  std::uint32_t conjunction() {
    std::uint32_t a = comparison();
    for (;;) {
      const std::uint32_t at = column();
      if (!accept("&&")) return a;
      const std::uint32_t b = comparison();
      want_truth(a, "&& and || combine comparisons (e.g. x < 1 && y > 2)");
      want_truth(b, "&& and || combine comparisons (e.g. x < 1 && y > 2)");
      a = binary(TreeOp::logical_and, a, b, at);
    }
  }

  std::optional<TreeOp> comparison_operator() {
    refuse_unsupported();
    if (accept("<=")) return TreeOp::less_equal;
    if (accept(">=")) return TreeOp::greater_equal;
    if (accept("<")) return TreeOp::less;
    if (accept(">")) return TreeOp::greater;
    return std::nullopt;
  }

  void refuse_unsupported() const {
    if (peek("==") || peek("!="))
      fail(std::string(text_.substr(pos_, 2)) +
               " is not supported: a restriction needs a g(x) <= 0 form "
               "(write abs(a - b) <= tolerance)",
           pos_);
    if (peek("?") || peek(":"))
      fail("the ?: operator is not supported (combine comparisons with && and ||)", pos_);
    if (peek("=") && !peek("==")) fail("assignments are not supported", pos_);
    if (peek("&") && !peek("&&")) fail("'&' is not an operator (write &&)", pos_);
    if (peek("|") && !peek("||")) fail("'|' is not an operator (write ||)", pos_);
  }

  std::uint32_t comparison() {
    const std::uint32_t a = sum();
    const std::uint32_t at = column();
    const auto op = comparison_operator();
    if (!op) return a;
    const std::uint32_t b = sum();
    const char* chained = "a comparison compares two numbers (write a < b && b < c, not a < b < c)";
    want_number(a, chained);
    want_number(b, chained);
    if (comparison_operator()) fail(chained, at);
    return binary(*op, a, b, at);
  }

  std::uint32_t sum() {
    std::uint32_t a = product();
    for (;;) {
      const std::uint32_t at = column();
      TreeOp op;
      if (accept("+"))
        op = TreeOp::add;
      else if (accept("-"))
        op = TreeOp::sub;
      else
        return a;
      const std::uint32_t b = product();
      want_number(a);
      want_number(b);
      a = binary(op, a, b, at);
    }
  }

  std::uint32_t product() {
    std::uint32_t a = sign();
    for (;;) {
      const std::uint32_t at = column();
      TreeOp op;
      if (accept("*"))
        op = TreeOp::mul;
      else if (accept("/"))
        op = TreeOp::div;
      else
        return a;
      const std::uint32_t b = sign();
      want_number(a);
      want_number(b);
      a = binary(op, a, b, at);
    }
  }

  std::uint32_t sign() {
    const std::uint32_t at = column();
    if (peek("!=")) refuse_unsupported();
    if (accept("!")) {
      const std::uint32_t a = sign();
      want_truth(a, "! negates a comparison (write !(x < 1))");
      return unary(TreeOp::logical_not, a, at);
    }
    if (accept("-")) {
      const std::uint32_t a = sign();
      want_number(a, "a sign applies to a number, not to a comparison");
      return unary(TreeOp::negate, a, at);
    }
    if (accept("+")) {
      const std::uint32_t a = sign();
      want_number(a, "a sign applies to a number, not to a comparison");
      return a;
    }
    return power();
  }

  std::uint32_t power() {
    const std::uint32_t a = primary();
    const std::uint32_t at = column();
    if (!accept("^")) return a;
    const std::uint32_t b = sign();
    want_number(a);
    want_number(b);
    return binary(TreeOp::pow, a, b, at);
  }

  std::uint32_t primary() {
    const std::uint32_t at = column();
    if (pos_ == text_.size()) fail("unexpected end of the expression", pos_);
    const char c = text_[pos_];
    if (digit(c) || (c == '.' && pos_ + 1 < text_.size() && digit(text_[pos_ + 1])))
      return number();
    if (name_start(c)) return name();
    if (accept("(")) {
      const std::uint32_t a = disjunction();
      if (!accept(")")) fail("')' expected", pos_);
      return a;
    }
    refuse_unsupported();
    if (c == ')') fail("unexpected ')'", at);
    fail("unexpected '" + std::string(1, c) + "'", at);
  }

  std::uint32_t number() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && digit(text_[pos_]))
      ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      while (pos_ < text_.size() && digit(text_[pos_]))
        ++pos_;
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t e = pos_ + 1;
      if (e < text_.size() && (text_[e] == '+' || text_[e] == '-')) ++e;
      if (e < text_.size() && digit(text_[e])) {
        pos_ = e;
        while (pos_ < text_.size() && digit(text_[pos_]))
          ++pos_;
      }
    }
    double v = 0;
    const char* b = text_.data() + start;
    const auto r = std::from_chars(b, text_.data() + pos_, v);
    if (r.ec != std::errc() || r.ptr != text_.data() + pos_) fail("malformed number", start);
    if (pos_ < text_.size() && name_char(text_[pos_])) fail("malformed number", start);
    skip();
    return constant(v, static_cast<std::uint32_t>(start));
  }

  std::uint32_t name() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && name_char(text_[pos_]))
      ++pos_;
    const std::string_view id = text_.substr(start, pos_ - start);
    const auto at = static_cast<std::uint32_t>(start);
    skip();
    if (peek("(")) return call(id, at);
    if (id == "_pi") return constant(std::numbers::pi, at);
    if (id == "_e") return constant(std::numbers::e, at);
    const auto i = d_.find(id);
    if (!i)
      fail("unknown variable '" + std::string(id) + "' (the components are " + component_list(d_) +
               ")",
           start);
    Node n;
    n.op = TreeOp::variable;
    n.var = static_cast<std::uint32_t>(*i);
    n.column = at;
    n.first = static_cast<std::uint32_t>(nodes_.size());
    return emit(n);
  }

  std::uint32_t call(std::string_view id, std::uint32_t at) {
    const FunctionName* f = nullptr;
    for (const FunctionName& g : kFunctions)
      if (g.name == id) f = &g;
    if (f == nullptr) fail("unknown function '" + std::string(id) + "'", at);
    accept("(");
    std::vector<std::uint32_t> args;
    if (!peek(")")) {
      for (;;) {
        const std::uint32_t a = disjunction();
        want_number(a);
        args.push_back(a);
        if (!accept(",")) break;
      }
    }
    if (!accept(")")) fail("')' or ',' expected", pos_);
    const std::string fname(f->name);
    if (args.empty()) fail("too few arguments to " + fname, at);
    if (f->arity > 0 && static_cast<int>(args.size()) != f->arity)
      fail(fname + " takes " + std::to_string(f->arity) + " argument" + (f->arity == 1 ? "" : "s") +
               ", not " + std::to_string(args.size()),
           at);
    if (f->arity == 1) return unary(f->op, args[0], at);
    if (f->op == TreeOp::angdiff) {
      const Node a = nodes_[args[0]];  // a copy: binary() may reallocate
      if (a.op != TreeOp::variable || !d_[a.var].circular)
        fail("angdiff's first argument must be a circular component (it gives the period)",
             a.column);
      const std::uint32_t n = binary(TreeOp::angdiff, args[0], args[1], at);
      nodes_[n].var = a.var;
      nodes_[n].value = d_[a.var].width();
      return n;
    }
    if (f->arity == 2) return binary(f->op, args[0], args[1], at);
    // Chains. Arguments were emitted in order, each after the previous one: folding the chain
    // left to right keeps postfix order, since only constants that are the last nodes fold.
    if (f->op == TreeOp::min || f->op == TreeOp::max) return chain(f->op, args, at);
    const std::uint32_t s = chain(TreeOp::add, args, at);
    if (f->op == TreeOp::add) return s;
    const std::uint32_t n = constant(static_cast<double>(args.size()), at);
    return binary(TreeOp::div, s, n, at);
  }

  // (((a0 op a1) op a2) ...): the arguments were emitted one after another, so the running
  // result must be rebuilt in postfix order: re-emit by moving each later argument's subtree.
  std::uint32_t chain(TreeOp op, const std::vector<std::uint32_t>& args, std::uint32_t at) {
    if (args.size() == 1) return args[0];
    // Cut the argument subtrees out, then emit a0, a1, op, a2, op, ... (a1's subtree follows
    // a0's already, so only the op nodes need inserting).
    std::vector<std::vector<Node>> parts;
    const std::uint32_t base = nodes_[args[0]].first;
    for (std::uint32_t a : args) {
      const std::uint32_t from = nodes_[a].first;
      parts.emplace_back(nodes_.begin() + from, nodes_.begin() + a + 1);
    }
    nodes_.resize(base);
    auto place = [&](std::vector<Node>& part) {
      // Indices inside the part are shifted to where it lands.
      const auto shift =
          static_cast<std::int64_t>(nodes_.size()) - static_cast<std::int64_t>(part.front().first);
      for (Node& n : part) {
        n.first = static_cast<std::uint32_t>(n.first + shift);
        if (n.op != TreeOp::constant && n.op != TreeOp::variable) {
          n.left = static_cast<std::uint32_t>(n.left + shift);
          n.right = static_cast<std::uint32_t>(n.right + shift);
        }
        nodes_.push_back(n);
      }
      return static_cast<std::uint32_t>(nodes_.size() - 1);
    };
    std::uint32_t r = place(parts[0]);
    for (std::size_t k = 1; k < parts.size(); ++k)
      r = binary(op, r, place(parts[k]), at);
    return r;
  }

  const Domain& d_;
  std::string_view text_;
  const std::string& field_;
  std::size_t pos_ = 0;
  std::vector<Node> nodes_;
};

}  // namespace

Tree parse(const Domain& d, std::string_view text, const std::string& field) {
  return Parser(d, text, field).run();
}

}  // namespace intervote::nlopt::detail
