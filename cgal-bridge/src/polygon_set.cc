// The Atherton-Weiler-Greenberg baseline on one receiver: receiver minus the union of the
// projected occluders, in CGAL's Polygon_set_2 (member join / intersection / difference).
// Polygon_set_2 validates every inserted polygon (simple, counter-clockwise) with
// CGAL_precondition, which throws since assertions are on.
#include "exact.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "penumbra-cgal/src/lib.rs.h"

namespace penumbra_cgal {
namespace {
using Polygon = CGAL::Polygon_2<Kernel>;
using Polygon_with_holes = CGAL::Polygon_with_holes_2<Kernel>;
using Polygon_set = CGAL::Polygon_set_2<Kernel>;

void push_ring(PolygonsOut &out, const Polygon &p, bool hole) {
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) {
    out.coords.push_back(ratio(v->x()));
    out.coords.push_back(ratio(v->y()));
  }
  out.ring_sizes.push_back(p.size());
  out.ring_is_hole.push_back(hole);
}
} // namespace

PolygonsOut cgal_lit_region(const rust::Vec<rust::String> &receiver,
                            const rust::Vec<rust::String> &occluders,
                            const rust::Vec<size_t> &occluder_sizes) {
  std::vector<Point> r = parse_points(receiver);
  std::vector<Point> o = parse_points(occluders);
  Polygon rp(r.begin(), r.end());
  std::vector<Polygon> occ;
  std::size_t at = 0;
  for (std::size_t n : occluder_sizes) {
    if (at + n > o.size()) throw std::invalid_argument("occluder sizes exceed coordinates");
    occ.emplace_back(o.begin() + at, o.begin() + at + n);
    at += n;
  }
  if (at != o.size()) throw std::invalid_argument("occluder sizes do not cover coordinates");

  Polygon_set lit(rp);  // validates the receiver (precondition)
  if (!occ.empty()) {
    Polygon_set shadow;
    shadow.join(occ.begin(), occ.end());
    shadow.intersection(rp);
    lit.difference(shadow);
  }
  std::vector<Polygon_with_holes> res;
  lit.polygons_with_holes(std::back_inserter(res));
  PolygonsOut out;
  for (const auto &pwh : res) {
    if (pwh.is_unbounded()) throw std::logic_error("unbounded lit region");
    push_ring(out, pwh.outer_boundary(), false);
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) push_ring(out, *h, true);
  }
  return out;
}
} // namespace penumbra_cgal
