// CGAL Arrangement_2 of segments with curve data counting multiplicities (as in CGAL's
// construction test): overlapping curves merge by adding their counts.
#include "exact.h"
#include "arr_out.h"

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <unordered_map>

#include "penumbra-cgal/src/lib.rs.h"

namespace penumbra_cgal {
namespace {
struct Add {
  std::size_t operator()(std::size_t a, std::size_t b) const { return a + b; }
};
using Seg_traits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_curve_data_traits_2<Seg_traits, std::size_t, Add>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Curve = Traits::Curve_2;
} // namespace

ArrangementOut cgal_arrange_segments(const rust::Vec<rust::String> &segments,
                                     const rust::Vec<rust::String> &points) {
  if (segments.size() % 4 != 0) throw std::invalid_argument("segments: need 4 coordinates each");
  std::vector<Point> ends = parse_points(segments);
  std::vector<Point> isolated = parse_points(points);
  std::vector<Curve> curves;
  curves.reserve(ends.size() / 2);
  for (size_t i = 0; i < ends.size(); i += 2) {
    if (ends[i] == ends[i + 1]) throw std::invalid_argument("zero-length segment");
    curves.emplace_back(Seg_traits::Curve_2(ends[i], ends[i + 1]), std::size_t(1));
  }
  Arrangement arr;
  CGAL::insert(arr, curves.begin(), curves.end());
  for (const Point &p : isolated) CGAL::insert_point(arr, p);

  ArrangementOut out;
  out.vertices = arr.number_of_vertices();
  out.edges = arr.number_of_edges();
  out.faces = arr.number_of_faces();
  out.isolated = arr.number_of_isolated_vertices();
  std::unordered_map<const void *, std::size_t> index;
  std::size_t k = 0;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v, ++k) {
    index[&*v] = k;
    std::string xn, xd, yn, yd;
    num_den(v->point().x(), xn, xd);
    num_den(v->point().y(), yn, yd);
    out.coords.push_back(rust::String(xn));
    out.coords.push_back(rust::String(xd));
    out.coords.push_back(rust::String(yn));
    out.coords.push_back(rust::String(yd));
    out.degrees.push_back(v->degree());
  }
  write_edges(arr, index, out.edge_ends, out.multiplicity);
  write_faces(arr, out.face_shapes);
  return out;
}
} // namespace penumbra_cgal
