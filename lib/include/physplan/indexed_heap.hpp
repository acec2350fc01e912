// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// An indexed binary heap of items 0, 1, 2, ... (cells, regions), ordered by keys the owner keeps
/// in a vector of its own (KPIECE's cell importance, Dijkstra's distances): the top is the item
/// with the smallest (or largest) key. Because it knows where each item sits, an item whose key
/// changed is re-ranked in place (update()) and any item can be removed: O(log n) each, top O(1).
/// The heap reads the owner's vector, so it cannot be copied (a copy would read the original's).
#pragma once

#include <cstddef>
#include <vector>

#include "physplan/types.hpp"

namespace physplan {

/// A binary heap of item indices ordered by the owner's keys, with update and removal in place.
class IndexedHeap {
 public:
  /// Whether top() is the item with the smallest key or the largest.
  enum class Order { kSmallestFirst, kLargestFirst };
  /// `keys[item]` is item's key; the vector must outlive the heap (it may grow).
  IndexedHeap(const std::vector<Real>& keys, Order order) : keys_(keys), order_(order) {}
  IndexedHeap(const IndexedHeap&) = delete;
  IndexedHeap& operator=(const IndexedHeap&) = delete;

  /// Whether the heap is empty, how many items it holds, and the top item (not empty).
  ///@{
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  Index top() const { return heap_.front(); }
  ///@}
  /// Whether `item` is in the heap.
  bool contains(Index item) const {
    return static_cast<std::size_t>(item) < position_.size() && position_[item] != kNoIndex;
  }

  /// Adds an item not in the heap, ranked by its key.
  void push(Index item) {  // an item not in the heap
    if (static_cast<std::size_t>(item) >= position_.size())
      position_.resize(static_cast<std::size_t>(item) + 1, kNoIndex);
    heap_.push_back(item);
    sift_up(heap_.size() - 1);
  }
  /// Re-ranks an item in the heap after its key changed.
  void update(Index item) {  // its key changed
    sift_up(static_cast<std::size_t>(position_[item]));
    sift_down(static_cast<std::size_t>(position_[item]));
  }
  /// push() or update(), whichever applies.
  void push_or_update(Index item) { contains(item) ? update(item) : push(item); }
  /// Removes an item in the heap.
  void remove(Index item) {
    const auto at = static_cast<std::size_t>(position_[item]);
    const Index last = heap_.back();
    heap_.pop_back();
    position_[item] = kNoIndex;
    if (last == item) return;
    place(at, last);
    update(last);
  }
  /// Empties the heap, keeping its memory (no allocation when it fills up again).
  void clear() {
    for (const Index item : heap_) position_[item] = kNoIndex;
    heap_.clear();
  }
  /// Makes room for `items` items without allocating again.
  void reserve(std::size_t items) {
    heap_.reserve(items);
    if (position_.size() < items) position_.resize(items, kNoIndex);
  }

 private:
  bool before(Index a, Index b) const {
    return order_ == Order::kSmallestFirst ? keys_[a] < keys_[b] : keys_[a] > keys_[b];
  }
  void place(std::size_t at, Index item) {
    heap_[at] = item;
    position_[item] = static_cast<Index>(at);
  }
  void sift_up(std::size_t at) {
    const Index item = heap_[at];
    while (at > 0) {
      const std::size_t parent = (at - 1) / 2;
      if (!before(item, heap_[parent])) break;
      place(at, heap_[parent]);
      at = parent;
    }
    place(at, item);
  }
  void sift_down(std::size_t at) {
    const Index item = heap_[at];
    for (;;) {
      std::size_t child = 2 * at + 1;
      if (child >= heap_.size()) break;
      if (child + 1 < heap_.size() && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], item)) break;
      place(at, heap_[child]);
      at = child;
    }
    place(at, item);
  }

  const std::vector<Real>& keys_;
  Order order_;
  std::vector<Index> heap_;
  std::vector<Index> position_;  ///< per item: its place in heap_, or kNoIndex outside it
};

}  // namespace physplan
