#include "rrt_replanner/planning/rrtx_obstacles.h"

#include <algorithm>
#include <cmath>

#include "rrt_replanner/planning/tree_checks.h"

namespace rrt_replanner {
namespace {

// The parent edges of `nodes` that are not blocked yet and meet the predictions.
std::vector<std::pair<int, int>> collidingParentEdges(const RrtxGraph& graph,
                                                      const std::vector<int>& nodes,
                                                      EdgeCollisions& edges) {
  std::vector<std::pair<int, int>> colliding;
  for (const int v : nodes) {
    const int parent = graph.node(v).parent;
    if (parent < 0 || graph.blocked(v, parent)) continue;
    if (edges.collides(v, parent)) colliding.emplace_back(v, parent);
  }
  return colliding;
}

// The nodes an edge may leave from to meet a sweep, in index order.
std::vector<int> nodesNearSweeps(const RrtxGraph& graph, const NearestNeighbors& nodes,
                                 const EdgeCollisions& edges, const double max_edge_length) {
  std::vector<char> seen(nodes.size(), 0);
  std::vector<int> near, found;
  for (const Box2& sweep : edges.sweeps()) {
    const Point2 centre{0.5 * (sweep.min_x + sweep.max_x), 0.5 * (sweep.min_y + sweep.max_y)};
    const double reach = 0.5 * norm(sweep.length(), sweep.width()) + max_edge_length;
    nodes.withinRadius(centre, reach, found);
    for (const int v : found) {
      if (seen[v] || !edges.mayCollide(graph.node(v).position, max_edge_length)) continue;
      seen[v] = 1;
      near.push_back(v);
    }
  }
  std::sort(near.begin(), near.end());
  return near;
}

}  // namespace

EdgeCollisions::EdgeCollisions(const RrtxGraph& graph, const MotionChecker& checker,
                               const RobotMoment& robot)
    : graph_(graph),
      checker_(checker),
      robot_(robot),
      sweeps_(predictedSweeps(checker, robot.now, robot.horizon)) {}

double EdgeCollisions::earliestTime(const Point2& p) const {
  return robot_.now + norm(p.x - robot_.position.x, p.y - robot_.position.y) /
                          checker_.params().timing.linear_speed;
}

bool EdgeCollisions::mayCollide(const Point2& p, const double max_edge_length) const {
  if (earliestTime(p) > robot_.now + robot_.horizon) return false;
  return std::any_of(sweeps_.begin(), sweeps_.end(),
                     [&](const Box2& sweep) { return sweep.grown(max_edge_length).contains(p); });
}

bool EdgeCollisions::collides(const int from, const int to) {
  const std::uint64_t key =
      (static_cast<std::uint64_t>(from) << 32) | static_cast<std::uint32_t>(to);
  const auto known = answers_.find(key);
  if (known != answers_.end()) return known->second;
  const Point2& a = graph_.node(from).position;
  const Point2& b = graph_.node(to).position;
  const double t = earliestTime(a);
  const Box2 box = Box2::around(a).including(b);
  bool result = false;
  if (t <= robot_.now + robot_.horizon &&
      std::any_of(sweeps_.begin(), sweeps_.end(),
                  [&](const Box2& sweep) { return sweep.overlaps(box); })) {
    // A straight drive: the turns at the nodes depend on the path, and the path handed out is
    // checked with them.
    const double yaw = std::atan2(b.y - a.y, b.x - a.x);
    result = checker_.checkMovingEdge(Pose2{a.x, a.y, yaw}, Pose2{b.x, b.y, yaw}, t).collides;
    ++checked_;
  }
  answers_.emplace(key, result);
  return result;
}

ObstacleUpdate RrtxObstacles::update(RrtxGraph& graph, const NearestNeighbors& nodes,
                                     const MotionChecker& checker, const RobotMoment& robot,
                                     const double max_edge_length) {
  ObstacleUpdate report;
  EdgeCollisions edges(graph, checker, robot);
  std::vector<std::pair<int, int>> still, freed;
  for (const std::pair<int, int>& edge : blocked_) {
    if (graph.findEdge(edge.first, edge.second) < 0) continue;  // culled with its node's ball
    (edges.collides(edge.first, edge.second) ? still : freed).push_back(edge);
  }
  const std::vector<int> near = nodesNearSweeps(graph, nodes, edges, max_edge_length);
  std::vector<std::pair<int, int>> blocked = collidingParentEdges(graph, near, edges);
  graph.updateEdges(blocked, freed);
  report.freed = static_cast<int>(freed.size());
  for (int round = 0; round < kMaxRounds && !blocked.empty(); ++round) {
    report.blocked += static_cast<int>(blocked.size());
    still.insert(still.end(), blocked.begin(), blocked.end());
    blocked = collidingParentEdges(graph, near, edges);
    if (!blocked.empty()) graph.updateEdges(blocked, {});
  }
  if (!blocked.empty()) {
    report.blocked += static_cast<int>(blocked.size());
    still.insert(still.end(), blocked.begin(), blocked.end());
  }
  blocked_ = std::move(still);
  report.checked = edges.checked();
  return report;
}

void RrtxObstacles::block(RrtxGraph& graph, const int from, const int to) {
  const std::pair<int, int> edge{from, to};
  if (std::find(blocked_.begin(), blocked_.end(), edge) == blocked_.end()) {
    blocked_.push_back(edge);
  }
  graph.updateEdges({edge}, {});
}

}  // namespace rrt_replanner
