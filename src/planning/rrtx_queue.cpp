#include "rrt_replanner/planning/rrtx_queue.h"

#include <stdexcept>

namespace rrt_replanner {

void RrtxQueue::clear() {
  heap_.clear();
  slot_of_.clear();
}

void RrtxQueue::reserveNodes(const int count) {
  if (count > static_cast<int>(slot_of_.size())) {
    slot_of_.resize(count, -1);
  }
}

bool RrtxQueue::contains(const int node) const {
  return node >= 0 && node < static_cast<int>(slot_of_.size()) && slot_of_[node] >= 0;
}

void RrtxQueue::insertOrUpdate(const int node, const RrtxKey& key) {
  if (node < 0) {
    throw std::invalid_argument("RrtxQueue: negative node index");
  }
  reserveNodes(node + 1);
  const Entry entry{key, node};
  int slot = slot_of_[node];
  if (slot < 0) {
    slot = static_cast<int>(heap_.size());
    heap_.push_back(entry);
    slot_of_[node] = slot;
    siftUp(slot);
    return;
  }
  const bool smaller = before(entry, heap_[slot]);
  heap_[slot] = entry;
  if (smaller) {
    siftUp(slot);
  } else {
    siftDown(slot);
  }
}

void RrtxQueue::remove(const int node) {
  if (!contains(node)) {
    return;
  }
  const int slot = slot_of_[node];
  slot_of_[node] = -1;
  const Entry last = heap_.back();
  heap_.pop_back();
  if (slot == static_cast<int>(heap_.size())) {
    return;
  }
  const bool smaller = before(last, heap_[slot]);
  place(slot, last);
  if (smaller) {
    siftUp(slot);
  } else {
    siftDown(slot);
  }
}

int RrtxQueue::top() const {
  if (heap_.empty()) {
    throw std::logic_error("RrtxQueue: top of an empty queue");
  }
  return heap_.front().node;
}

RrtxKey RrtxQueue::topKey() const {
  if (heap_.empty()) {
    throw std::logic_error("RrtxQueue: key of an empty queue");
  }
  return heap_.front().key;
}

int RrtxQueue::pop() {
  const int node = top();
  remove(node);
  return node;
}

// Equal keys are ordered by node index, so that the order nodes leave in never depends on the
// heap's history.
bool RrtxQueue::before(const Entry& a, const Entry& b) {
  if (a.key < b.key) {
    return true;
  }
  if (b.key < a.key) {
    return false;
  }
  return a.node < b.node;
}

void RrtxQueue::place(const int slot, const Entry& entry) {
  heap_[slot] = entry;
  slot_of_[entry.node] = slot;
}

void RrtxQueue::siftUp(int slot) {
  const Entry entry = heap_[slot];
  while (slot > 0) {
    const int parent = (slot - 1) / 2;
    if (!before(entry, heap_[parent])) {
      break;
    }
    place(slot, heap_[parent]);
    slot = parent;
  }
  place(slot, entry);
}

void RrtxQueue::siftDown(int slot) {
  const Entry entry = heap_[slot];
  const int count = static_cast<int>(heap_.size());
  while (true) {
    int child = 2 * slot + 1;
    if (child >= count) {
      break;
    }
    if (child + 1 < count && before(heap_[child + 1], heap_[child])) {
      ++child;
    }
    if (!before(heap_[child], entry)) {
      break;
    }
    place(slot, heap_[child]);
    slot = child;
  }
  place(slot, entry);
}

}  // namespace rrt_replanner
