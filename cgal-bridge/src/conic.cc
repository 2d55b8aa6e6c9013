// CGAL Arrangement_2 of conic arcs (Arr_conic_traits_2 over CORE's exact algebraic numbers,
// CGAL 5.5's constructor API) with curve data counting multiplicities, as arrangement.cc does
// for segments. Arc ends arrive as quadratic surds a + b·sqrt(d) per coordinate, built exactly
// as CORE expressions; vertices leave as enclosing double intervals.
#include <CGAL/Arr_conic_traits_2.h>
#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/CORE_algebraic_number_traits.h>
#include <CGAL/Cartesian.h>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "arr_out.h"

#include "penumbra-cgal/src/lib.rs.h"

namespace penumbra_cgal {
namespace {
using Nt_traits = CGAL::CORE_algebraic_number_traits;
using Rational = Nt_traits::Rational;
using Algebraic = Nt_traits::Algebraic;
using Rat_kernel = CGAL::Cartesian<Rational>;
using Alg_kernel = CGAL::Cartesian<Algebraic>;
using Conic_traits = CGAL::Arr_conic_traits_2<Rat_kernel, Alg_kernel, Nt_traits>;
using Arc = Conic_traits::Curve_2;
using Alg_point = Conic_traits::Point_2;
struct Add {
  std::size_t operator()(std::size_t a, std::size_t b) const { return a + b; }
};
using Traits = CGAL::Arr_curve_data_traits_2<Conic_traits, std::size_t, Add>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Curve = Traits::Curve_2;

// "p" or "p/q" -> CORE rational.
Rational parse_rat(const rust::String &s) {
  std::string t(s);
  auto slash = t.find('/');
  std::string n = slash == std::string::npos ? t : t.substr(0, slash);
  std::string d = slash == std::string::npos ? std::string("1") : t.substr(slash + 1);
  CORE::BigInt num(n.c_str()), den(d.c_str());
  if (den == 0) throw std::invalid_argument("zero denominator in " + t);
  return Rational(num, den);
}

// a + b sqrt(d), exactly.
Algebraic surd(const rust::String &a, const rust::String &b, const rust::String &d) {
  Rational dv = parse_rat(d);
  if (CGAL::sign(dv) == CGAL::NEGATIVE) throw std::invalid_argument("negative radicand");
  Algebraic e = Algebraic(parse_rat(a));
  Rational bv = parse_rat(b);
  if (CGAL::sign(bv) != CGAL::ZERO) e = e + Algebraic(bv) * CORE::sqrt(Algebraic(dv));
  return e;
}
// CORE's doubleInterval (behind to_interval) decides lo == hi by the sign of x − double(x),
// and was seen to return the point interval [0.075, 0.075] for a vertex whose exact x is 3/40
// (a line-line crossing, linear-tetrahedra demo, receiver 0). Widened by two ulps each way.
std::pair<double, double> widen(std::pair<double, double> i) {
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    i.first = std::nextafter(i.first, -inf);
    i.second = std::nextafter(i.second, inf);
  }
  return i;
}
} // namespace

// Per arc 19 strings: r s t u v w (r x² + s y² + t xy + u x + v y + w = 0), the orientation
// ("-1" clockwise, "0" a segment, "1" counterclockwise), then the source's x and y and the
// target's x and y, each as a, b, d of a + b·sqrt(d).
ConicArrangementOut cgal_arrange_conics(const rust::Vec<rust::String> &arcs) {
  const std::size_t K = 19;
  if (arcs.size() % K != 0) throw std::invalid_argument("conic arcs: need 19 strings each");
  std::vector<Curve> curves;
  for (std::size_t i = 0; i < arcs.size(); i += K) {
    Rational c[6];
    for (int j = 0; j < 6; ++j) c[j] = parse_rat(arcs[i + j]);
    std::string o(arcs[i + 6]);
    CGAL::Orientation orient = o == "1"    ? CGAL::COUNTERCLOCKWISE
                               : o == "-1" ? CGAL::CLOCKWISE
                               : o == "0"  ? CGAL::COLLINEAR
                                           : throw std::invalid_argument("orientation " + o);
    auto at = [&](std::size_t k) { return surd(arcs[k], arcs[k + 1], arcs[k + 2]); };
    Alg_point src(at(i + 7), at(i + 10)), tgt(at(i + 13), at(i + 16));
    Arc arc(c[0], c[1], c[2], c[3], c[4], c[5], orient, src, tgt);
    if (!arc.is_valid())
      throw std::invalid_argument("invalid conic arc " + std::to_string(i / K) +
                                  " (an end off the conic, or an unbounded arc)");
    curves.emplace_back(arc, std::size_t(1));
  }
  Arrangement arr;
  CGAL::insert(arr, curves.begin(), curves.end());

  ConicArrangementOut out;
  out.vertices = arr.number_of_vertices();
  out.edges = arr.number_of_edges();
  out.faces = arr.number_of_faces();
  out.isolated = arr.number_of_isolated_vertices();
  std::unordered_map<const void *, std::size_t> index;
  std::size_t k = 0;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v, ++k) {
    index[&*v] = k;
    auto x = widen(CGAL::to_interval(v->point().x()));
    auto y = widen(CGAL::to_interval(v->point().y()));
    out.boxes.push_back(x.first);
    out.boxes.push_back(x.second);
    out.boxes.push_back(y.first);
    out.boxes.push_back(y.second);
    out.degrees.push_back(v->degree());
  }
  write_edges(arr, index, out.edge_ends, out.multiplicity);
  write_faces(arr, out.face_shapes);
  return out;
}
} // namespace penumbra_cgal
