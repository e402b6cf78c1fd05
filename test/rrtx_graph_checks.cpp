#include "rrtx_graph_checks.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>

namespace rrt_replanner::rrtx_test {

int insertWithin(RrtxGraph& graph, const Point2& point, const double radius,
                 const std::function<bool(const Point2&, const Point2&)>& blocked_now) {
  std::vector<RrtxNeighbour> out, in;
  for (int u = 0; u < graph.size(); ++u) {
    const Point2& other = graph.node(u).position;
    const double length = planarDistance(point, other);
    if (length <= radius) {
      out.push_back({u, length, blocked_now && blocked_now(point, other)});
      in.push_back({u, length, blocked_now && blocked_now(other, point)});
    }
  }
  return graph.addNode(point, out, in, radius);
}

Point2 steer(const RrtxGraph& graph, const Point2& sample, const double step) {
  int nearest = 0;
  for (int u = 1; u < graph.size(); ++u) {
    if (planarDistance(sample, graph.node(u).position) <
        planarDistance(sample, graph.node(nearest).position)) {
      nearest = u;
    }
  }
  const Point2& from = graph.node(nearest).position;
  const double reach = planarDistance(from, sample);
  if (reach <= step) {
    return sample;
  }
  return Point2{from.x + (sample.x - from.x) * step / reach,
                from.y + (sample.y - from.y) * step / reach};
}

namespace {

// Inserts the points in passes, each one as soon as it touches the graph, until a pass adds none
// (the rest have no neighbour within the radius).
void insertAllThatConnect(RrtxGraph& graph, std::vector<Point2> waiting, const double radius) {
  size_t before = 0;
  while (waiting.size() != before) {
    before = waiting.size();
    std::vector<Point2> later;
    for (const Point2& p : waiting) {
      if (insertWithin(graph, p, radius) < 0) {
        later.push_back(p);
      }
    }
    waiting.swap(later);
  }
}

}  // namespace

void buildGrid(RrtxGraph& graph, const int side, const unsigned seed) {
  graph.addRoot(Point2{0.0, 0.0});
  std::vector<Point2> points;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      if (i != 0 || j != 0) {
        points.push_back(Point2{static_cast<double>(i), static_cast<double>(j)});
      }
    }
  }
  std::mt19937_64 rng(seed);
  std::shuffle(points.begin(), points.end(), rng);
  insertAllThatConnect(graph, points, std::sqrt(2.0) * 1.001);
}

void buildRandomGeometric(RrtxGraph& graph, const int count, const double extent,
                          const double radius, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> coordinate(0.0, extent);
  graph.addRoot(Point2{extent / 2.0, extent / 2.0});
  std::vector<Point2> points;
  for (int i = 0; i < count; ++i) {
    const double x = coordinate(rng);
    points.push_back(Point2{x, coordinate(rng)});
  }
  insertAllThatConnect(graph, points, radius);
}

ShortestPaths dijkstra(const RrtxGraph& graph) {
  const double inf = RrtxNode::kInfinity;
  ShortestPaths result{std::vector<double>(graph.size(), inf), std::vector<int>(graph.size(), 0)};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  result.cost[0] = 0.0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [cost, u] = open.top();
    open.pop();
    if (cost > result.cost[u]) {
      continue;
    }
    for (const int id : graph.inEdges(u)) {
      const RrtxEdge& e = graph.edge(id);
      const double through_u = e.length + cost;
      if (!e.blocked && through_u < result.cost[e.from]) {
        result.cost[e.from] = through_u;
        result.hops[e.from] = result.hops[u] + 1;
        open.push({through_u, e.from});
      }
    }
  }
  return result;
}

namespace {

double distanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double squared = dx * dx + dy * dy;
  const double t =
      squared > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / squared, 0.0, 1.0) : 0.0;
  return norm(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool segmentsCross(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return cross(a, b, c) * cross(a, b, d) < 0.0 && cross(c, d, a) * cross(c, d, b) < 0.0;
}

std::vector<int> edgesWhere(const RrtxGraph& graph,
                            const std::function<bool(const Point2&, const Point2&)>& hit) {
  std::vector<int> ids;
  for (int v = 0; v < graph.size(); ++v) {
    for (const int id : graph.outEdges(v)) {
      const RrtxEdge& e = graph.edge(id);
      if (hit(graph.node(e.from).position, graph.node(e.to).position)) {
        ids.push_back(id);
      }
    }
  }
  return ids;
}

}  // namespace

std::vector<int> edgesNearDisc(const RrtxGraph& graph, const Point2& centre, const double radius) {
  return edgesWhere(graph, [&](const Point2& a, const Point2& b) {
    return distanceToSegment(centre, a, b) < radius;
  });
}

std::vector<int> edgesCrossing(const RrtxGraph& graph, const Point2& a, const Point2& b) {
  return edgesWhere(graph,
                    [&](const Point2& p, const Point2& q) { return segmentsCross(a, b, p, q); });
}

std::vector<std::pair<int, int>> endsOf(const RrtxGraph& graph, const std::vector<int>& ids) {
  std::vector<std::pair<int, int>> ends;
  for (const int id : ids) {
    ends.emplace_back(graph.edge(id).from, graph.edge(id).to);
  }
  return ends;
}

namespace {

// The parent chain from v: within size() steps to the root, over unblocked edges.
std::string parentChainViolation(const RrtxGraph& graph, const int v) {
  int u = v;
  for (int steps = 0; u != 0; ++steps) {
    const int p = graph.node(u).parent;
    if (p < 0 || steps > graph.size()) {
      return "the parents from " + std::to_string(v) + " do not reach the root";
    }
    if (graph.blocked(u, p)) {
      return "the parent edge " + std::to_string(u) + " -> " + std::to_string(p) +
             " is blocked or missing";
    }
    u = p;
  }
  return "";
}

std::string childrenViolation(const RrtxGraph& graph) {
  std::vector<int> count(graph.size(), 0);
  for (int v = 0; v < graph.size(); ++v) {
    if (graph.node(v).parent >= 0) {
      ++count[graph.node(v).parent];
    }
  }
  for (int v = 0; v < graph.size(); ++v) {
    std::vector<int> children = graph.children(v);
    std::sort(children.begin(), children.end());
    const bool unique = std::adjacent_find(children.begin(), children.end()) == children.end();
    const bool inverse = std::all_of(children.begin(), children.end(),
                                     [&](const int c) { return graph.node(c).parent == v; });
    if (!unique || !inverse || static_cast<int>(children.size()) != count[v]) {
      return "the children of " + std::to_string(v) + " are not the inverse of the parents";
    }
  }
  return "";
}

std::string nodeViolation(const RrtxGraph& graph, const ShortestPaths& best, const int v) {
  const RrtxNode& n = graph.node(v);
  const double eps = graph.epsilon();
  std::ostringstream error;
  error.precision(17);
  error << "node " << v << " (g " << n.g << ", lmc " << n.lmc << ", parent " << n.parent
        << ", Dijkstra " << best.cost[v] << ", " << best.hops[v] << " edges): ";
  if (!std::isfinite(best.cost[v])) {
    const bool cut_off = std::isinf(n.g) && std::isinf(n.lmc) && n.parent == -1;
    return cut_off ? "" : error.str() + "cut off but not at infinity with no parent";
  }
  const double tolerance = 1e-9 * (1.0 + best.cost[v]);
  if (eps == 0.0 ? !(n.g == best.cost[v] && n.lmc == n.g)
                 : !(n.g >= best.cost[v] - tolerance &&
                     n.g <= best.cost[v] + eps * best.hops[v] + tolerance)) {
    return error.str() + "g is not the shortest path's cost";
  }
  if (v == 0) {
    return n.parent == -1 ? "" : error.str() + "the root has a parent";
  }
  const std::string chain = parentChainViolation(graph, v);
  if (!chain.empty()) {
    return error.str() + chain;
  }
  const RrtxNode& p = graph.node(n.parent);
  const double through_parent = graph.edge(graph.findEdge(v, n.parent)).length + p.g;
  if (eps == 0.0 ? n.g != through_parent : std::abs(n.g - through_parent) > eps + tolerance) {
    return error.str() + "g differs from d(v, parent) + g(parent)";
  }
  return "";
}

}  // namespace

std::string shortestPathTreeViolation(const RrtxGraph& graph) {
  if (graph.queueSize() != 0) {
    return "the queue holds " + std::to_string(graph.queueSize()) + " nodes";
  }
  const ShortestPaths best = dijkstra(graph);
  for (int v = 0; v < graph.size(); ++v) {
    const std::string error = nodeViolation(graph, best, v);
    if (!error.empty()) {
      return error;
    }
  }
  return childrenViolation(graph);
}

std::vector<NodeState> snapshot(const RrtxGraph& graph) {
  std::vector<NodeState> states;
  for (int v = 0; v < graph.size(); ++v) {
    states.push_back({graph.node(v).g, graph.node(v).lmc, graph.node(v).parent});
  }
  return states;
}

}  // namespace rrt_replanner::rrtx_test
