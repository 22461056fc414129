// Backward projections (projections.hpp). libm results are moved outward by libm_down /
// libm_up (at least 9 ulps, glibc's documented bound); + - * / and sqrt by Boost.Interval with
// the outward rounding policy of outward_interval.hpp.

#include "projections.hpp"

#include <algorithm>

namespace intervote::nlopt::detail {

namespace {

namespace bi = boost::numeric::interval_lib;
using I = Interval;

I pi() {
  return bi::pi<I>();
}
I half_pi() {
  return bi::pi_half<I>();
}
I two_pi() {
  return bi::pi_twice<I>();
}

double apply1(Fn1 f, double v) {
  switch (f) {
    case Fn1::sinh:
      return std::sinh(v);
    case Fn1::asinh:
      return std::asinh(v);
    case Fn1::exp:
      return std::exp(v);
    case Fn1::exp2:
      return std::exp2(v);
    case Fn1::exp10:
      return std::pow(10.0, v);
  }
  return v;
}

// The n-th root of v >= 0 (n >= 1), or the signed root of v < 0 for odd n, rounded down / up.
double root(double v, int n, bool up) {
  if (v == 0 || std::isinf(v) || n == 1) return v;
  if (v < 0) return -root(-v, n, !up);
  OutwardRounding r;
  if (n == 2) return up ? r.sqrt_up(v) : r.sqrt_down(v);
  const double y = std::pow(v, 1.0 / n);
  // 1/n is rounded (relative error 2^-53), which moves v^(1/n) by |ln v| / n * 2^-53 relative.
  const double eps = (std::fabs(std::log(v)) / n + 8) * 0x1p-50;
  return up ? next_up(y * (1 + eps)) : next_down(y * (1 - eps));
}

// v^(1/c) for v >= 0 and a non-integer constant c, rounded down / up.
double real_root(double v, double c, bool up) {
  if (v == 0) return c > 0 ? 0 : kInf;
  if (std::isinf(v)) return c > 0 ? kInf : 0;
  const double y = std::pow(v, 1.0 / c);
  const double eps = (std::fabs(std::log(v) / c) + 8) * 0x1p-50;
  return up ? next_up(y * (1 + eps)) : std::max(0.0, next_down(y * (1 - eps)));
}

// The hull of the points of x in base1 + k p or base2 + k p for some integer k.
I periodic(const I& x, const I& base1, const I& base2, const I& period) {
  if (!std::isfinite(x.lower()) || !std::isfinite(x.upper())) return x;
  if (std::max(std::fabs(x.lower()), std::fabs(x.upper())) > 1e12) return x;
  const double p = period.lower();
  if (x.upper() - x.lower() > 8 * p) return x;  // many periods: at most slivers at the ends
  double lo = kInf, hi = -kInf;
  for (const I* b : {&base1, &base2}) {
    if (!is_empty(*b)) {
      lo = std::min(lo, b->lower());
      hi = std::max(hi, b->upper());
    }
  }
  if (lo > hi) return I::empty();
  const double k0 = std::floor((x.lower() - hi) / p) - 1;
  const double k1 = std::ceil((x.upper() - lo) / p) + 1;
  I r = I::empty();
  for (double k = k0; k <= k1; ++k)
    for (const I* b : {&base1, &base2})
      if (!is_empty(*b)) r = join(r, meet(x, fix(*b + I(k) * period)));
  return r;
}

I symmetric(const I& x, const I& r) {
  return join(meet(x, r), meet(x, -r));
}

}  // namespace

I solve_mul(const I& x, const I& z, const I& y) {
  if (is_empty(x) || is_empty(y) || is_empty(z)) return I::empty();
  const bool y0 = contains(y, 0), z0 = contains(z, 0);
  if (y0 && z0) return x;
  if (!y0) return meet(x, fix(z / y));
  if (y.lower() == 0 && y.upper() == 0) return I::empty();
  OutwardRounding r;
  const bool positive = z.lower() > 0;
  I out = I::empty();
  if (y.upper() > 0)  // y in (0, hi]
    out = join(out, meet(x, positive ? I(r.div_down(z.lower(), y.upper()), kInf)
                                     : I(-kInf, r.div_up(z.upper(), y.upper()))));
  if (y.lower() < 0)  // y in [lo, 0)
    out = join(out, meet(x, positive ? I(-kInf, r.div_up(z.lower(), y.lower()))
                                     : I(r.div_down(z.upper(), y.lower()), kInf)));
  return out;
}

I inverse_power(const I& x, const I& z, int n) {
  if (n == 0) return contains(z, 1) ? x : I::empty();
  if (n < 0) {
    // w = x^-n with w z = 1.
    const I w = fix(boost::numeric::pow(x, -n));
    const I w2 = solve_mul(w, I(1.0, 1.0), z);
    if (is_empty(w2)) return w2;
    return inverse_power(x, w2, -n);
  }
  if (n % 2 == 0) {
    const I zz = meet(z, I(0, kInf));
    if (is_empty(zz)) return zz;
    return symmetric(x, I(root(zz.lower(), n, false), root(zz.upper(), n, true)));
  }
  return meet(x, I(root(z.lower(), n, false), root(z.upper(), n, true)));
}

I inverse_real_power(const I& z, double c) {
  const I zz = meet(z, I(0, kInf));
  if (is_empty(zz)) return zz;
  if (c > 0) return I(real_root(zz.lower(), c, false), real_root(zz.upper(), c, true));
  return meet(I(real_root(zz.upper(), c, false), real_root(zz.lower(), c, true)), I(0, kInf));
}

bool inverse_general_power(I& a, I& b, const I& z) {
  if (!(a.lower() > 0)) return true;  // negative bases with integer exponents are defined
  const I l = fix(boost::numeric::log(a));
  const I w = fix(b * l);
  const I zz = meet(z, I(0, kInf));
  if (is_empty(zz)) return false;
  const I lw(zz.lower() == 0 ? -kInf : libm_down(std::log(zz.lower())),
             std::isinf(zz.upper()) ? kInf : libm_up(std::log(zz.upper())));
  const I w2 = meet(w, lw);
  if (is_empty(w2)) return false;
  const I l2 = solve_mul(l, w2, b);
  if (!narrow(b, solve_mul(b, w2, l)) || is_empty(l2)) return false;
  const double lo = l2.lower() == -kInf ? 0 : std::max(0.0, libm_down(std::exp(l2.lower())));
  const double hi = libm_up(std::exp(l2.upper()));
  return narrow(a, I(lo, hi));
}

I inverse_sin(const I& x, const I& z) {
  const I zz = meet(z, I(-1, 1));
  if (is_empty(zz)) return zz;
  const I base(libm_down(std::asin(zz.lower())), libm_up(std::asin(zz.upper())));
  return periodic(x, base, fix(pi() - base), two_pi());
}

I inverse_cos(const I& x, const I& z) {
  const I zz = meet(z, I(-1, 1));
  if (is_empty(zz)) return zz;
  const I base(libm_down(std::acos(zz.upper())), libm_up(std::acos(zz.lower())));
  return periodic(x, base, -base, two_pi());
}

I inverse_tan(const I& x, const I& z) {
  const I base(libm_down(std::atan(z.lower())), libm_up(std::atan(z.upper())));
  return periodic(x, base, I::empty(), pi());
}

I inverse_asin(const I& z) {
  const I h = half_pi();
  if (z.lower() > h.upper() || z.upper() < -h.upper()) return I::empty();
  const double lo = z.lower() <= -h.lower() ? -1 : std::max(-1.0, libm_down(std::sin(z.lower())));
  const double hi = z.upper() >= h.lower() ? 1 : std::min(1.0, libm_up(std::sin(z.upper())));
  return {lo, hi};
}

I inverse_acos(const I& z) {
  const I p = pi();
  if (z.upper() < 0 || z.lower() > p.upper()) return I::empty();
  const double lo = z.upper() >= p.lower() ? -1 : std::max(-1.0, libm_down(std::cos(z.upper())));
  const double hi = z.lower() <= 0 ? 1 : std::min(1.0, libm_up(std::cos(z.lower())));
  return {lo, hi};
}

I inverse_atan(const I& z) {
  const I h = half_pi();
  if (z.lower() > h.upper() || z.upper() < -h.upper()) return I::empty();
  const double lo = z.lower() <= -h.lower() ? -kInf : libm_down(std::tan(z.lower()));
  const double hi = z.upper() >= h.lower() ? kInf : libm_up(std::tan(z.upper()));
  return {lo, hi};
}

I monotone(const I& z, Fn1 f) {
  return {libm_down(apply1(f, z.lower())), libm_up(apply1(f, z.upper()))};
}

I inverse_cosh(const I& x, const I& z) {
  const I zz = meet(z, I(1, kInf));
  if (is_empty(zz)) return zz;
  return symmetric(
      x, I(std::max(0.0, libm_down(std::acosh(zz.lower()))), libm_up(std::acosh(zz.upper()))));
}

I inverse_tanh(const I& z) {
  const I zz = meet(z, I(-1, 1));
  if (is_empty(zz)) return zz;
  // A point's tanh is evaluated in double, which saturates: tanh(y) rounds to 1 from y ~ 19.06
  // on, so a z-bound near ±1 stands for a long range of y. z is widened by the forward rounding
  // (4 ulps of a value near 1, absolute) before atanh, whose slope there is huge.
  constexpr double kForward = 0x1p-51;
  const double lo = zz.lower() - kForward, hi = zz.upper() + kForward;
  return {lo <= -1 ? -kInf : libm_down(std::atanh(lo)), hi >= 1 ? kInf : libm_up(std::atanh(hi))};
}

I inverse_acosh(const I& z) {
  const I zz = meet(z, I(0, kInf));
  if (is_empty(zz)) return zz;
  return {std::max(1.0, libm_down(std::cosh(zz.lower()))), libm_up(std::cosh(zz.upper()))};
}

I inverse_atanh(const I& z) {
  return {std::max(-1.0, libm_down(std::tanh(z.lower()))),
          std::min(1.0, libm_up(std::tanh(z.upper())))};
}

I inverse_exp(const I& z) {
  if (!(z.upper() > 0)) return I::empty();
  return {z.lower() <= 0 ? -kInf : libm_down(std::log(z.lower())),
          std::isinf(z.upper()) ? kInf : libm_up(std::log(z.upper()))};
}

I inverse_log(const I& z, Fn1 power) {
  const I r = monotone(z, power);
  return meet(r, I(0, kInf));
}

I inverse_sqrt(const I& z) {
  const I zz = meet(z, I(0, kInf));
  if (is_empty(zz)) return zz;
  OutwardRounding r;
  return {r.mul_down(zz.lower(), zz.lower()), r.mul_up(zz.upper(), zz.upper())};
}

I inverse_abs(const I& x, const I& z) {
  const I zz = meet(z, I(0, kInf));
  if (is_empty(zz)) return zz;
  return symmetric(x, zz);
}

I inverse_sign(const I& z) {
  I r = I::empty();
  if (contains(z, -1)) r = join(r, I(-kInf, 0));
  if (contains(z, 0)) r = join(r, I(0, 0));
  if (contains(z, 1)) r = join(r, I(0, kInf));
  return r;
}

I inverse_rint(const I& z) {
  // floor(x + 0.5) = k for x in [k - 0.5, k + 0.5); in double x + 0.5 may round up to k from
  // just below k - 0.5, so the bounds move two ulps outward.
  const double lo = std::ceil(z.lower()), hi = std::floor(z.upper());
  if (!(lo <= hi)) return I::empty();
  OutwardRounding r;
  return {std::isinf(lo) ? lo : next_down(next_down(r.sub_down(lo, 0.5))),
          std::isinf(hi) ? hi : next_up(next_up(r.add_up(hi, 0.5)))};
}

bool inverse_atan2(I& y, I& x, const I& z) {
  const I p = pi(), h = half_pi();
  const I zz = meet(z, I(-p.upper(), p.upper()));
  if (is_empty(zz)) return false;
  I rx = I::empty(), ry = I::empty();
  for (int q = 0; q < 4; ++q) {
    static constexpr int kSx[] = {1, -1, -1, 1}, kSy[] = {1, 1, -1, -1};
    const I angles = q == 0   ? I(0, h.upper())
                     : q == 1 ? I(h.lower(), p.upper())
                     : q == 2 ? I(-p.upper(), -h.lower())
                              : I(-h.upper(), 0);
    const I zq = meet(zz, angles);
    if (is_empty(zq)) continue;
    I xq = meet(x, kSx[q] > 0 ? I(0, kInf) : I(-kInf, 0));
    I yq = meet(y, kSy[q] > 0 ? I(0, kInf) : I(-kInf, 0));
    if (is_empty(xq) || is_empty(yq)) continue;
    const bool off_pole = q == 0   ? zq.upper() < h.lower()
                          : q == 3 ? zq.lower() > -h.lower()
                          : q == 1 ? zq.lower() > h.upper()
                                   : zq.upper() < -h.upper();
    if (off_pole) {
      // Within a quadrant tan is increasing and y = x tan(angle).
      const I t(libm_down(std::tan(zq.lower())), libm_up(std::tan(zq.upper())));
      if (!narrow(yq, fix(xq * t))) continue;
      xq = solve_mul(xq, yq, t);
      if (is_empty(xq)) continue;
    }
    rx = join(rx, xq);
    ry = join(ry, yq);
  }
  return narrow(x, rx) && narrow(y, ry);
}

bool inverse_min(I& a, I& b, const I& z) {
  if (!narrow(a, I(z.lower(), kInf)) || !narrow(b, I(z.lower(), kInf))) return false;
  if (b.lower() > z.upper()) return narrow(a, z);
  if (a.lower() > z.upper()) return narrow(b, z);
  return true;
}

bool inverse_max(I& a, I& b, const I& z) {
  if (!narrow(a, I(-kInf, z.upper())) || !narrow(b, I(-kInf, z.upper()))) return false;
  if (b.upper() < z.lower()) return narrow(a, z);
  if (a.upper() < z.lower()) return narrow(b, z);
  return true;
}

namespace {
// The k with t - k p meeting [-p/2, p/2], for a bounded t narrower than a few periods.
bool shifts(const I& t, double period, double& k0, double& k1) {
  if (!std::isfinite(t.lower()) || !std::isfinite(t.upper())) return false;
  if (t.upper() - t.lower() > 8 * period) return false;
  // Past 2^40 periods from 0 the shifts are no longer consecutive doubles (k + 1 == k): no
  // contraction there (the caller keeps the ranges it has).
  if (std::fabs(t.lower()) > std::ldexp(period, 40) ||
      std::fabs(t.upper()) > std::ldexp(period, 40))
    return false;
  k0 = std::floor((t.lower() - period / 2) / period) - 1;
  k1 = std::ceil((t.upper() + period / 2) / period) + 1;
  return true;
}
}  // namespace

I forward_angdiff(const I& a, const I& b, double period) {
  const I range(-period / 2, period / 2);
  const I t = fix(a - b);
  double k0 = 0, k1 = 0;
  if (t.upper() - t.lower() >= period || !shifts(t, period, k0, k1)) return range;
  I r = I::empty();
  for (double k = k0; k <= k1; ++k)
    r = join(r, meet(fix(t - I(k) * I(period)), range));
  return r;
}

bool inverse_angdiff(I& a, I& b, const I& z, double period) {
  const I d = meet(z, I(-period / 2, period / 2));
  if (is_empty(d)) return false;
  const I t = fix(a - b);
  double k0 = 0, k1 = 0;
  if (!shifts(t, period, k0, k1)) return true;
  I tt = I::empty();
  for (double k = k0; k <= k1; ++k)
    tt = join(tt, meet(t, fix(d + I(k) * I(period))));
  if (is_empty(tt)) return false;
  return narrow(a, fix(tt + b)) && narrow(b, fix(a - tt));
}

}  // namespace intervote::nlopt::detail
