#include "rrt_replanner/planning/rrtx_obstacles.h"

#include <algorithm>
#include <cmath>

#include "rrt_replanner/planning/tree_checks.h"

namespace rrt_replanner {
namespace {

double distance(const Point2& a, const Point2& b) { return norm(a.x - b.x, a.y - b.y); }

// The length of the robot's best way to the goal through the graph: the straight line onto a
// node within `reach`, then its cost-to-go (free or not, that line: this is a bound, not a path).
double bestCost(const RrtxGraph& graph, const NearestNeighbors& nodes, const RobotMoment& robot) {
  std::vector<int> near;
  nodes.withinRadius(robot.position, robot.reach, near);
  if (near.empty()) near.push_back(nodes.nearest(robot.position));
  double best = RrtxNode::kInfinity;
  for (const int v : near) {
    best = std::min(best, distance(robot.position, graph.node(v).position) + graph.node(v).g);
  }
  return best;
}

// The edges of `nodes` that are not blocked yet and meet the predictions, for the nodes that may
// lie on a way shorter than `bound`: each node's parent edge, and when that one is blocked, or
// blocked now, all its out-edges, which its new parent will be chosen from.
std::vector<std::pair<int, int>> collidingEdges(const RrtxGraph& graph,
                                                const std::vector<int>& nodes, const Point2& robot,
                                                const double bound, EdgeCollisions& edges) {
  std::vector<std::pair<int, int>> colliding;
  for (const int v : nodes) {
    const RrtxNode& node = graph.node(v);
    if (!(distance(robot, node.position) + node.g <= bound)) continue;
    if (node.parent >= 0 && !graph.blocked(v, node.parent) && !edges.collides(v, node.parent)) {
      continue;
    }
    for (const int id : graph.outEdges(v)) {
      const RrtxEdge& edge = graph.edge(id);
      if (!edge.blocked && edges.collides(v, edge.to)) colliding.emplace_back(v, edge.to);
    }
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
  // The edges blocked before: freed when the predictions have left them; checked again only when
  // a way through them could be within the bound (else they stay as they are). Could: straight
  // lines from the robot and on to the goal, not the cost-to-go, which other blocked edges may
  // make infinite (edges blocked one behind the other would keep each other blocked for good).
  const double bound = wayBound(graph, nodes, robot);
  const Point2& goal = graph.node(0).position;
  std::vector<std::pair<int, int>> still, freed;
  for (const std::pair<int, int>& edge : blocked_) {
    const int id = graph.findEdge(edge.first, edge.second);
    if (id < 0) continue;  // culled with its node's ball
    const Point2& from = graph.node(edge.first).position;
    const double through = distance(robot.position, from) + graph.edge(id).length +
                           distance(graph.node(edge.second).position, goal);
    const bool collides = edges.mayCollide(from, max_edge_length) &&
                          (!(through <= bound) || edges.collides(edge.first, edge.second));
    (collides ? still : freed).push_back(edge);
  }
  graph.updateEdges({}, freed);
  report.freed = static_cast<int>(freed.size());
  const std::vector<int> near = nodesNearSweeps(graph, nodes, edges, max_edge_length);
  for (int round = 0; round < kMaxRounds; ++round) {
    // Each round's blocking makes some ways longer: the next looks as far as the new best.
    const std::vector<std::pair<int, int>> blocked =
        collidingEdges(graph, near, robot.position, wayBound(graph, nodes, robot), edges);
    if (blocked.empty()) break;
    graph.updateEdges(blocked, {});
    report.blocked += static_cast<int>(blocked.size());
    still.insert(still.end(), blocked.begin(), blocked.end());
  }
  blocked_ = std::move(still);
  report.checked = edges.checked();
  return report;
}

double RrtxObstacles::wayBound(const RrtxGraph& graph, const NearestNeighbors& nodes,
                               const RobotMoment& robot) {
  const double best = bestCost(graph, nodes, robot);
  // A robot boxed in has no way at all: the edges that matter are those of the way it had (the
  // straight line to the goal and a half, before it had one), not every edge near the traffic.
  if (std::isfinite(best)) {
    last_best_ = best;
  } else if (!std::isfinite(last_best_)) {
    last_best_ = 1.5 * distance(robot.position, graph.node(0).position);
  }
  return last_best_ + kCostSlack;
}

void RrtxObstacles::block(RrtxGraph& graph, const int from, const int to) {
  const std::pair<int, int> edge{from, to};
  if (std::find(blocked_.begin(), blocked_.end(), edge) == blocked_.end()) {
    blocked_.push_back(edge);
  }
  graph.updateEdges({edge}, {});
}

}  // namespace rrt_replanner
