// The narrowphase through FCL: the swept hull as a convex prism against the obstacle as a box,
// with FCL's own GJK (GST_INDEP: GST_LIBCCD misses touching contacts; doc/design.md, "FCL: where it
// is used and where it is not"). Same answer as polygonOverlapsRect (a test checks they agree),
// about 20 times slower because FCL builds its convex's adjacency on every construction; selectable
// with Narrowphase::kFclGjk.
#pragma once

#include "rrt_replanner/collision/convex_2d.h"

namespace rrt_replanner {

// Same contract as polygonOverlapsRect; the inflation grows the box (conservative).
bool fclHullOverlapsRect(const Point2* polygon, int n, double inflation, const Box2& rect);

}  // namespace rrt_replanner
