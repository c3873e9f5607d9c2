#pragma once
/// A task's body for the executive: a function pointer plus a context pointer, so
/// calling it never allocates (unlike std::function, which may).

#include <utility>

namespace cohort::runtime::exec {

/// A non-owning callable: `fn(context)`. Copying copies two pointers. The object a
/// TaskFn points at is owned by the caller and must outlive every call.
class TaskFn {
 public:
  /// The plain-function form: called with the context given at construction.
  using Function = void (*)(void* context);

  /// An empty TaskFn (`empty()` is true); the executive refuses a task with one.
  constexpr TaskFn() = default;
  /// Calls `fn(context)`; `context` may be null if `fn` ignores it.
  constexpr TaskFn(Function fn, void* context) : fn_(fn), context_(context) {}

  /// Calls `object()` on the caller-owned `object` (a lambda, a functor, ...).
  template <typename T>
  static TaskFn of(T& object) {
    return TaskFn(&call_object<T>, const_cast<void*>(static_cast<const void*>(&object)));
  }
  /// Refused: a temporary would be gone before the first call.
  template <typename T>
  static TaskFn of(const T&& object) = delete;

  /// Calls `(object.*Method)()` on the caller-owned `object`, e.g.
  /// `TaskFn::member<&Controller::step>(controller)`.
  template <auto Method, typename T>
  static TaskFn member(T& object) {
    return TaskFn(&call_member<Method, T>, const_cast<void*>(static_cast<const void*>(&object)));
  }
  /// Refused: a temporary would be gone before the first call.
  template <auto Method, typename T>
  static TaskFn member(const T&& object) = delete;

  /// True when there is nothing to call.
  constexpr bool empty() const { return fn_ == nullptr; }
  /// Runs the task body. Precondition: `!empty()`.
  void operator()() const { fn_(context_); }

 private:
  template <typename T>
  static void call_object(void* context) {
    (*static_cast<T*>(context))();
  }
  template <auto Method, typename T>
  static void call_member(void* context) {
    (static_cast<T*>(context)->*Method)();
  }

  Function fn_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace cohort::runtime::exec
