#pragma once

// Random formulas of the predicate language, as text, for the expression tree and contractor
// tests. Numbers are printed exactly (%.17g) and negative ones in parentheses.

#include <cstdio>
#include <string>
#include <vector>

#include "intervote/random.hpp"

namespace nltest {

struct FormulaOptions {
  std::vector<std::string> variables{"x", "y", "z"};
  bool negation = false;   // ! (not in muparser's language)
  double lo = -4, hi = 4;  // range of random constants
};

class FormulaGenerator {
 public:
  FormulaGenerator(intervote::Rng& rng, FormulaOptions o = {}) : rng_(rng), o_(std::move(o)) {}

  std::string number() {
    static const char* const kNice[] = {"2", "3", "0.5", "1", "10", "0.25", "_pi", "_e"};
    if (rng_.uniform() < 0.4) return kNice[rng_.index(8)];
    return exact(rng_.uniform(o_.lo, o_.hi));
  }
  std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return v < 0 ? "(" + std::string(buf) + ")" : std::string(buf);
  }
  std::string variable() { return o_.variables[rng_.index(o_.variables.size())]; }

  std::string numeric(int depth) {
    const double u = rng_.uniform();
    if (depth <= 0 || u < 0.25) return rng_.uniform() < 0.7 ? variable() : number();
    const int d = depth - 1;
    switch (rng_.index(9)) {
      case 0:
      case 1: {
        static const char* const kOps[] = {" + ", " - ", " * ", " / "};
        return "(" + numeric(d) + kOps[rng_.index(4)] + numeric(d) + ")";
      }
      case 2: {
        static const char* const kExponents[] = {"2", "3", "4", "-1", "-2", "0.5", "1.5", "(1/3)"};
        return "(" + numeric(d) + ")^" + kExponents[rng_.index(8)];
      }
      case 3:
        return "-(" + numeric(d) + ")";  // muparser refuses --x
      case 4:
      case 5: {
        static const char* const kFns[] = {
            "sin", "cos",  "tan",   "asin", "acos", "atan", "sinh", "cosh",  "tanh",  "exp",  "ln",
            "log", "log2", "log10", "sqrt", "abs",  "sign", "rint", "asinh", "acosh", "atanh"};
        return std::string(kFns[rng_.index(21)]) + "(" + numeric(d) + ")";
      }
      case 6: {
        static const char* const kFns2[] = {"atan2", "min", "max", "sum", "avg"};
        std::string s = std::string(kFns2[rng_.index(5)]) + "(" + numeric(d) + ", " + numeric(d);
        if (s[0] != 'a' || s[1] == 'v')
          if (rng_.uniform() < 0.3) s += ", " + numeric(d);
        return s + ")";
      }
      case 7:
        return "(" + variable() + ")^(" + numeric(d) + ")";
      default:
        return numeric(d);
    }
  }

  std::string comparison(int depth) {
    static const char* const kCmp[] = {" < ", " <= ", " > ", " >= "};
    static const char* const kOps[] = {" + ", " - ", " * ", " / "};
    // A variable on the left, so that no comparison is of constants alone: muparser folds one
    // into a number (our parser keeps it a comparison). Kept also because the tests' formula
    // streams, and so what they cover, are fixed by their seeds.
    std::string a = numeric(depth);
    if (rng_.uniform() < 0.5)
      a = variable() + kOps[rng_.index(4)] + a;
    else
      a = "(" + a + ")" + kOps[rng_.index(4)] + variable();
    const std::string b = rng_.uniform() < 0.6 ? number() : numeric(depth - 1);
    return a + kCmp[rng_.index(4)] + b;
  }

  std::string predicate(int depth) {
    const double u = rng_.uniform();
    if (depth <= 0 || u < 0.4) return comparison(2);
    const int d = depth - 1;
    if (o_.negation && u < 0.5) return "!(" + predicate(d) + ")";
    return "(" + predicate(d) + (rng_.uniform() < 0.5 ? " && " : " || ") + predicate(d) + ")";
  }

 private:
  intervote::Rng& rng_;
  FormulaOptions o_;
};

}  // namespace nltest
