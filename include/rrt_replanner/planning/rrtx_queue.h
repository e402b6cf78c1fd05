// RRTX's priority queue of inconsistent nodes (Otte & Frazzoli, IJRR 2016): an indexed binary
// min-heap over node indices, keyed (min(g, lmc), g) compared lexicographically. A node is in it
// at most once; its position is kept per node so that a key can be updated or a node removed in
// O(log n) without searching (verifyQueue and verifyOrphan do both on every obstacle change).
#pragma once

#include <vector>

namespace rrt_replanner {

// The queue's order: the smaller cost-to-go first, ties broken by the smaller g.
struct RrtxKey {
  double first;
  double second;
};

inline bool operator<(const RrtxKey& a, const RrtxKey& b) {
  return a.first < b.first || (a.first == b.first && a.second < b.second);
}

class RrtxQueue {
 public:
  void clear();
  // Makes room for nodes 0 .. count - 1 (a node index past it grows the queue on demand).
  void reserveNodes(int count);

  bool empty() const { return heap_.empty(); }
  int size() const { return static_cast<int>(heap_.size()); }
  bool contains(int node) const;
  // Adds `node` with `key`, or moves it to `key` if it is in the queue already.
  void insertOrUpdate(int node, const RrtxKey& key);
  // Removes `node` if it is in the queue.
  void remove(int node);
  int top() const;  // the node with the smallest key; the queue must not be empty
  RrtxKey topKey() const;
  int pop();

 private:
  struct Entry {
    RrtxKey key;
    int node;
  };
  static bool before(const Entry& a, const Entry& b);
  void place(int slot, const Entry& entry);
  void siftUp(int slot);
  void siftDown(int slot);

  std::vector<Entry> heap_;
  std::vector<int> slot_of_;  // per node: its slot in heap_, or -1 when not queued
};

}  // namespace rrt_replanner
