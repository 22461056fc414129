// muparser -> Program. The parser is used once per expression, under a lock (a mu::Parser is
// not safe to share, and we take no chances with its statics); evaluation never touches it.

#include <algorithm>
#include <array>
#include <mutex>
#include <numbers>

#include <muParser.h>

#include "intervote/error.hpp"
#include "program.hpp"

namespace intervote::nlopt::detail {

namespace {

constexpr std::array<FunctionInfo, 26> kFunctions{{
    {"sin", Fn::sin, 1},     {"cos", Fn::cos, 1},     {"tan", Fn::tan, 1},
    {"asin", Fn::asin, 1},   {"acos", Fn::acos, 1},   {"atan", Fn::atan, 1},
    {"sinh", Fn::sinh, 1},   {"cosh", Fn::cosh, 1},   {"tanh", Fn::tanh, 1},
    {"asinh", Fn::asinh, 1}, {"acosh", Fn::acosh, 1}, {"atanh", Fn::atanh, 1},
    {"exp", Fn::exp, 1},     {"ln", Fn::ln, 1},       {"log", Fn::ln, 1},
    {"log2", Fn::log2, 1},   {"log10", Fn::log10, 1}, {"sqrt", Fn::sqrt, 1},
    {"abs", Fn::abs, 1},     {"sign", Fn::sign, 1},   {"rint", Fn::rint, 1},
    {"atan2", Fn::atan2, 2}, {"min", Fn::min, -1},    {"max", Fn::max, -1},
    {"sum", Fn::sum, -1},    {"avg", Fn::avg, -1},
}};

// The bytecode layout and optimiser rules below were checked against this release.
constexpr std::string_view kKnownVersion = "2.3.3";

// Callbacks muparser calls when it folds constants: the same definitions as evaluation.
double call_1(void* info, double x) {
  const double args[] = {x};
  return call(static_cast<const FunctionInfo*>(info)->fn, args);
}
double call_2(void* info, double x, double y) {
  const double args[] = {x, y};
  return call(static_cast<const FunctionInfo*>(info)->fn, args);
}
double call_n(void* info, const double* args, int n) {
  return call(static_cast<const FunctionInfo*>(info)->fn,
              std::span<const double>(args, static_cast<std::size_t>(std::max(n, 0))));
}
double unary_minus(double x) {
  return -x;
}
double unary_plus(double x) {
  return x;
}

void define_functions(mu::Parser& p) {
  p.ClearFun();
  p.ClearConst();
  p.ClearInfixOprt();
  p.ClearPostfixOprt();
  p.ClearOprt();
  p.DefineInfixOprt("-", unary_minus);
  p.DefineInfixOprt("+", unary_plus);
  auto define = [&](const FunctionInfo& f) {
    void* info = const_cast<FunctionInfo*>(&f);
    if (f.arity == 1) p.DefineFunUserData(f.name, call_1, info);
    if (f.arity == 2) p.DefineFunUserData(f.name, call_2, info);
    if (f.arity < 0) p.DefineFunUserData(f.name, call_n, info);
  };
  for (const FunctionInfo& f : kFunctions)
    define(f);
  // muparser's own _pi is 3.141592653589 when built with GCC (a speed hack in its header).
  p.DefineConst("_pi", std::numbers::pi);
  p.DefineConst("_e", std::numbers::e);
}

const FunctionInfo* function_of(const mu::SToken& t) {
  for (const FunctionInfo& f : kFunctions)
    if (t.Fun.cb._pUserData == &f) return &f;
  return nullptr;
}

std::string component_list(const Domain& d) {
  std::string s;
  for (const Component& c : d.components())
    s += (s.empty() ? "" : ", ") + c.name;
  return s;
}

enum class Kind { number, truth };

constexpr const char* kNumbers =
    "comparisons can only be combined with && and || (a truth value is not a number)";

class Reader {
 public:
  Reader(const Domain& d, std::span<const double> slots, std::span<const std::size_t> components,
         const std::string& field)
      : d_(d), slots_(slots), components_(components), field_(field) {}

  Program read(const mu::ParserByteCode& bc) {
    Program p;
    p.domain = d_;
    const mu::SToken* t = bc.GetBase();
    for (std::size_t k = 0; k < bc.GetSize() && t[k].Cmd != mu::cmEND; ++k) {
      p.code.push_back(instruction(t[k]));
      p.stack = std::max(p.stack, kinds_.size());
    }
    if (kinds_.size() != 1) fail("internal: the compiled expression does not leave one value");
    p.predicate = kinds_.back() == Kind::truth;
    for (const Instr& in : p.code)
      if (in.op >= Op::var && in.op <= Op::var_pow4) p.variables.push_back(in.var);
    std::sort(p.variables.begin(), p.variables.end());
    p.variables.erase(std::unique(p.variables.begin(), p.variables.end()), p.variables.end());
    return p;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(field_, what); }

  std::uint32_t component(const double* ptr) const {
    if (ptr < slots_.data() || ptr >= slots_.data() + slots_.size())
      fail("internal: the compiled expression reads an unknown variable");
    return static_cast<std::uint32_t>(components_[static_cast<std::size_t>(ptr - slots_.data())]);
  }

  void pop(Kind want, int n, const char* what) {
    for (int i = 0; i < n; ++i) {
      if (kinds_.empty()) fail("internal: malformed bytecode");
      if (kinds_.back() != want) fail(what);
      kinds_.pop_back();
    }
  }

  Instr instruction(const mu::SToken& t) {
    Instr in;
    auto binary = [&](Op op) {
      pop(Kind::number, 2, kNumbers);
      kinds_.push_back(Kind::number);
      in.op = op;
    };
    auto compare = [&](Op op) {
      pop(Kind::number, 2,
          "a comparison compares two numbers (write a < b && b < c, not a < b < c)");
      kinds_.push_back(Kind::truth);
      in.op = op;
    };
    auto logic = [&](Op op) {
      pop(Kind::truth, 2, "&& and || combine comparisons (e.g. x < 1 && y > 2)");
      kinds_.push_back(Kind::truth);
      in.op = op;
    };
    switch (t.Cmd) {
      case mu::cmVAL:
        in.op = Op::constant;
        in.a = t.Val.data2;
        kinds_.push_back(Kind::number);
        break;
      case mu::cmVAR:
      case mu::cmVARMUL:
        in.var = component(t.Val.ptr);
        in.op = t.Cmd == mu::cmVAR && t.Val.data == 1 && t.Val.data2 == 0 ? Op::var : Op::var_mul;
        in.a = t.Val.data;
        in.b = t.Val.data2;
        kinds_.push_back(Kind::number);
        break;
      case mu::cmVARPOW2:
      case mu::cmVARPOW3:
      case mu::cmVARPOW4:
        in.var = component(t.Val.ptr);
        in.op = t.Cmd == mu::cmVARPOW2   ? Op::var_pow2
                : t.Cmd == mu::cmVARPOW3 ? Op::var_pow3
                                         : Op::var_pow4;
        kinds_.push_back(Kind::number);
        break;
      case mu::cmADD:
        binary(Op::add);
        break;
      case mu::cmSUB:
        binary(Op::sub);
        break;
      case mu::cmMUL:
        binary(Op::mul);
        break;
      case mu::cmDIV:
        binary(Op::div);
        break;
      case mu::cmPOW:
        binary(Op::pow);
        break;
      case mu::cmLT:
        compare(Op::less);
        break;
      case mu::cmLE:
        compare(Op::less_equal);
        break;
      case mu::cmGT:
        compare(Op::greater);
        break;
      case mu::cmGE:
        compare(Op::greater_equal);
        break;
      case mu::cmLAND:
        logic(Op::logical_and);
        break;
      case mu::cmLOR:
        logic(Op::logical_or);
        break;
      case mu::cmEQ:
      case mu::cmNEQ:
        fail(
            "== and != are not supported: a restriction needs a g(x) <= 0 form "
            "(write abs(a - b) <= tolerance)");
      case mu::cmIF:
      case mu::cmELSE:
      case mu::cmENDIF:
        fail("the ?: operator is not supported (combine comparisons with && and ||)");
      case mu::cmASSIGN:
        fail("assignments are not supported");
      case mu::cmFUNC:
        function(t, in);
        break;
      default:
        fail("unsupported construct (muparser opcode " + std::to_string(static_cast<int>(t.Cmd)) +
             ")");
    }
    return in;
  }

  void function(const mu::SToken& t, Instr& in) {
    const int argc = t.Fun.argc < 0 ? -t.Fun.argc : t.Fun.argc;
    if (t.Fun.cb._pUserData == nullptr) {  // an infix operator
      const auto raw = t.Fun.cb._pRawFun;
      const bool minus = raw == reinterpret_cast<mu::erased_fun_type>(&unary_minus);
      const bool plus = raw == reinterpret_cast<mu::erased_fun_type>(&unary_plus);
      if ((!minus && !plus) || argc != 1) fail("internal: unknown operator in the bytecode");
      pop(Kind::number, 1, "a sign applies to a number, not to a comparison");
      kinds_.push_back(Kind::number);
      in.op = minus ? Op::negate : Op::call;
      if (plus) {  // the identity, as a sum of one term
        in.fn = Fn::sum;
        in.argc = 1;
      }
      return;
    }
    const FunctionInfo* f = function_of(t);
    if (f == nullptr) fail("internal: unknown function in the bytecode");
    if (argc < 1 || (f->arity > 0 && argc != f->arity))
      fail(std::string("wrong number of arguments to ") + f->name);
    pop(Kind::number, argc, kNumbers);
    kinds_.push_back(Kind::number);
    in.op = Op::call;
    in.fn = f->fn;
    in.argc = static_cast<std::uint32_t>(argc);
  }

  const Domain& d_;
  std::span<const double> slots_;
  std::span<const std::size_t> components_;
  const std::string& field_;
  std::vector<Kind> kinds_;
};

// muparser reports "foo(x)" as an unexpected parenthesis: name the unknown function instead.
std::string syntax_error(const mu::ParserError& e, std::string_view text) {
  const int pos = e.GetPos();
  if (e.GetCode() == mu::ecUNEXPECTED_PARENS && pos > 0 &&
      static_cast<std::size_t>(pos) <= text.size()) {
    auto ident = [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    };
    std::size_t start = static_cast<std::size_t>(pos);
    while (start > 0 && ident(text[start - 1]))
      --start;
    if (start < static_cast<std::size_t>(pos))
      return "unknown function '" + std::string(text.substr(start, pos - start)) +
             "' at position " + std::to_string(start);
  }
  return "syntax error: " + e.GetMsg();
}

std::mutex& parser_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::span<const FunctionInfo> functions() {
  return kFunctions;
}

Program compile(const Domain& domain, std::string_view text, const std::string& field) {
  const std::lock_guard<std::mutex> lock(parser_mutex());
  mu::Parser p;
  const std::string version = p.GetVersion(mu::pviBRIEF);
  if (version.substr(0, kKnownVersion.size()) != kKnownVersion)
    throw Error("muparser " + version + " is not a release intervote reads bytecode from (" +
                std::string(kKnownVersion) + ")");
  std::vector<std::string> names;
  try {
    define_functions(p);
    p.SetExpr(std::string(text));
    // Without variables defined, muparser lists every name the expression uses.
    for (const auto& [name, ptr] : p.GetUsedVar())
      names.push_back(name);
  } catch (const mu::ParserError& e) {
    throw InputError(field, syntax_error(e, text));
  }
  std::vector<std::size_t> components;
  for (const std::string& name : names) {
    const auto i = domain.find(name);
    if (!i)
      throw InputError(field, "unknown variable '" + name + "' (the components are " +
                                  component_list(domain) + ")");
    components.push_back(*i);
  }
  std::vector<double> slots(names.size(), 0.0);  // never resized: muparser keeps pointers
  try {
    for (std::size_t k = 0; k < names.size(); ++k)
      p.DefineVar(names[k], &slots[k]);
    p.Eval();  // muparser builds its bytecode on the first evaluation
    if (p.GetNumResults() != 1)
      throw InputError(field, "one expression expected, not a comma-separated list");
    Reader reader(domain, slots, components, field);
    return reader.read(p.GetByteCode());
  } catch (const mu::ParserError& e) {
    throw InputError(field, syntax_error(e, text));
  }
}

}  // namespace intervote::nlopt::detail
