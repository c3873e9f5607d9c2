#pragma once
/// What the C++ that cnlc emits includes: the controller contract, parameters,
/// configuration checks, and the two small types CNL adds to the runtime (a list
/// input's view of its sources, the FSA state a network shows). Kept light: it is
/// included by every generated controller (and by nothing else: cnlc itself does not
/// link the runtime). The two types keep the namespace cohort::cnl, the names CNL
/// code spells (`type State = "cohort::cnl::State";`, `cohort::cnl::List<T>`).

#include "cohort/runtime/command.hpp"
#include "cohort/runtime/config_check.hpp"
#include "cohort/runtime/controller.hpp"
#include "cohort/runtime/label.hpp"
#include "cohort/runtime/perception.hpp"

#include <cstddef>
#include <cstdint>

namespace cohort::cnl {

/// A list input as a procedure's body sees it: the outputs of its sources, in the
/// order they were wired, read in place (no copies).
template <class T>
class List {
 public:
  template <std::size_t N>
  explicit List(T const* const (&items)[N]) : items_(items), size_(N) {}

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const { return *items_[i]; }

  class Iterator {
   public:
    explicit Iterator(const T* const* at) : at_(at) {}
    const T& operator*() const { return **at_; }
    Iterator& operator++() {
      ++at_;
      return *this;
    }
    bool operator!=(const Iterator& other) const { return at_ != other.at_; }

   private:
    const T* const* at_;
  };
  Iterator begin() const { return Iterator(items_); }
  Iterator end() const { return Iterator(items_ + size_); }

 private:
  const T* const* items_;
  std::size_t size_;
};

/// A constant of type T from a CNL constant's C++ (`{1, 2}` gives make<Vec2>(1, 2)):
/// one spelling for every type, where `T(...)` would not parse for `const X*`.
template <class T, class... Args>
constexpr T make(Args&&... args) {
  return T(static_cast<Args&&>(args)...);
}

/// The FSA state a network shows (its public node of type State): copied into the
/// command's fsa_state and fsa_state_name each cycle.
struct State {
  std::int32_t index = -1;  ///< -1: no state.
  runtime::Label name;
};

}  // namespace cohort::cnl
