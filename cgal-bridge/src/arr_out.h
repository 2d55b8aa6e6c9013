// Shared by arrangement.cc and conic.cc (never by bridge.h): an Arrangement_2's edges and
// faces written to the bridge's flat lists.
#pragma once
#include <cstddef>
#include <unordered_map>

#include "rust/cxx.h"

namespace penumbra_cgal {
// Per edge its two end vertices (`index`: each vertex's position in the output, by address)
// and its curve data (the multiplicity).
template <class Arr>
void write_edges(const Arr &arr, const std::unordered_map<const void *, std::size_t> &index,
                 rust::Vec<std::size_t> &ends, rust::Vec<std::size_t> &multiplicity) {
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    ends.push_back(index.at(&*e->source()));
    ends.push_back(index.at(&*e->target()));
    multiplicity.push_back(e->curve().data());
  }
}

// The number of halfedges around a connected component of a face's boundary.
template <class Ccb> std::size_t ccb_length(Ccb first) {
  std::size_t n = 0;
  Ccb c = first;
  do {
    ++n;
  } while (++c != first);
  return n;
}

// Per face, in CGAL's iteration order: the halfedges on its outer boundary (0 for the
// unbounded face), the number of holes, each hole's halfedge count, and the number of
// isolated vertices in it.
template <class Arr> void write_faces(const Arr &arr, rust::Vec<std::size_t> &shapes) {
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    shapes.push_back(f->is_unbounded() ? 0 : ccb_length(f->outer_ccb()));
    shapes.push_back(f->number_of_holes());
    for (auto h = f->holes_begin(); h != f->holes_end(); ++h) shapes.push_back(ccb_length(*h));
    shapes.push_back(f->number_of_isolated_vertices());
  }
}
} // namespace penumbra_cgal
