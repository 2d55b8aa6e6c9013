// The plain interface seen by cxx: no CGAL types here (CGAL lives in the .cc files).
#pragma once
#include "rust/cxx.h"

namespace penumbra_cgal {
struct ArrangementOut;
struct PolygonsOut;
struct ConicArrangementOut;

ArrangementOut cgal_arrange_segments(const rust::Vec<rust::String> &segments,
                                     const rust::Vec<rust::String> &points);

PolygonsOut cgal_lit_region(const rust::Vec<rust::String> &receiver,
                            const rust::Vec<rust::String> &occluders,
                            const rust::Vec<size_t> &occluder_sizes);
ConicArrangementOut cgal_arrange_conics(const rust::Vec<rust::String> &arcs);
} // namespace penumbra_cgal
