// Shared by the .cc files (never by bridge.h): CGAL's exact kernel and exact string I/O.
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Fraction_traits.h>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rust/cxx.h"

namespace penumbra_cgal {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using ET = CGAL::Exact_kernel_selector<Kernel>::Exact_kernel::FT;
using Point = Kernel::Point_2;

// "p" or "p/q" (already checked on the Rust side; checked again here) -> exact FT.
inline FT parse_ft(const rust::String &s) {
  std::string t(s);
  auto slash = t.find('/');
  std::string n = slash == std::string::npos ? t : t.substr(0, slash);
  std::string d = slash == std::string::npos ? std::string("1") : t.substr(slash + 1);
  using Traits = CGAL::Fraction_traits<ET>;
  typename Traits::Numerator_type num(n.c_str());
  typename Traits::Denominator_type den(d.c_str());
  if (den == 0) throw std::invalid_argument("zero denominator in " + t);
  ET q;
  typename Traits::Compose compose;
  q = compose(num, den);
  return FT(q);
}

template <class N> std::string to_dec(const N &n) {
  std::ostringstream o;
  o << n;
  return o.str();
}

// Exact numerator and denominator (lowest terms, denominator > 0).
inline void num_den(const FT &x, std::string &n, std::string &d) {
  ET e = CGAL::exact(x);
  using Traits = CGAL::Fraction_traits<ET>;
  typename Traits::Numerator_type num;
  typename Traits::Denominator_type den;
  typename Traits::Decompose()(e, num, den);
  if (den < 0) {
    num = -num;
    den = -den;
  }
  n = to_dec(num);
  d = to_dec(den);
}

inline rust::String ratio(const FT &x) {
  std::string n, d;
  num_den(x, n, d);
  return rust::String(n + "/" + d);
}

inline std::vector<Point> parse_points(const rust::Vec<rust::String> &c) {
  if (c.size() % 2 != 0) throw std::invalid_argument("odd number of coordinates");
  std::vector<Point> out;
  out.reserve(c.size() / 2);
  for (size_t i = 0; i < c.size(); i += 2) out.emplace_back(parse_ft(c[i]), parse_ft(c[i + 1]));
  return out;
}
} // namespace penumbra_cgal
