#pragma once
/// A list with a fixed capacity, stored inline: filling it never allocates, so
/// perception can be refilled every cycle inside the executive's loop.

#include <algorithm>
#include <array>
#include <cstddef>

namespace cohort::runtime {

/// Holds up to `Capacity` values. `push_back` on a full list drops the value and
/// counts it in `dropped()`, so a sensor that sees more than fits is never hidden.
template <typename T, std::size_t Capacity>
class BoundedList {
 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  BoundedList() : items_{} {}
  // A copy takes the values in use, not the whole capacity: a perception with a few
  // obstacles copies a few, not 128 (the simulator copies one per robot per tick).
  BoundedList(const BoundedList& other) : size_(other.size_), dropped_(other.dropped_) {
    std::copy(other.begin(), other.end(), items_.begin());
  }
  BoundedList& operator=(const BoundedList& other) {
    if (this != &other) {
      std::copy(other.begin(), other.end(), items_.begin());
      size_ = other.size_;
      dropped_ = other.dropped_;
    }
    return *this;
  }
  ~BoundedList() = default;

  static constexpr std::size_t capacity() { return Capacity; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == Capacity; }
  /// Values offered while the list was full, since the last `clear()`.
  std::size_t dropped() const { return dropped_; }

  /// Appends `value`; returns false (and counts a drop) when full.
  bool push_back(const T& value) {
    if (size_ == Capacity) {
      ++dropped_;
      return false;
    }
    items_[size_++] = value;
    return true;
  }
  void clear() {
    size_ = 0;
    dropped_ = 0;
  }

  T& operator[](std::size_t i) { return items_[i]; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }

 private:
  std::array<T, Capacity> items_;
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace cohort::runtime
