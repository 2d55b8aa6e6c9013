// Shared by arrangement.cc and conic.cc (never by bridge.h): an Arrangement_2's edges written
// to the bridge's flat lists.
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
} // namespace penumbra_cgal
