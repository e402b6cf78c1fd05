#include "rrt_replanner/planning/bit_star_queue.h"

#include <tuple>

namespace rrt_replanner {

bool QueuedEdge::operator>(const QueuedEdge& other) const {
  return std::tie(key, to_cost, from, to, to_sample) >
         std::tie(other.key, other.to_cost, other.from, other.to, other.to_sample);
}

bool SearchQueue::vertexFirst() const {
  return !vertices_.empty() && (edges_.empty() || vertices_.top().first <= edges_.top().key);
}

int SearchQueue::popVertex() {
  const int v = vertices_.top().second;
  vertices_.pop();
  return v;
}

QueuedEdge SearchQueue::popEdge() {
  const QueuedEdge edge = edges_.top();
  edges_.pop();
  return edge;
}

void SearchQueue::clear() {
  vertices_ = {};
  edges_ = {};
}

}  // namespace rrt_replanner
