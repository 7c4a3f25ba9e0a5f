#pragma once
// A value made on first use and shared by every copy of the handle: a field
// loaded from a file decodes its subfields, and assembles its transport, only
// when something needs them (rendering does not).
//
// The first thread to ask makes it; threads that ask meanwhile help with the
// TBB work inside (tbb::collaborative_call_once), so a lazy value made inside
// a parallel loop neither deadlocks nor idles the other threads. If making it
// throws, the exception reaches the thread that asked and the next use tries
// again. After that, each use costs one atomic load.
#include <tbb/collaborative_call_once.h>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

namespace vlf {

template <typename T> class Deferred {
public:
  Deferred() : Deferred(T{}) {}
  // Made already; implicit, as std::optional's is.
  Deferred(T value) : state_(std::make_shared<State>()) {
    state_->value.emplace(std::move(value));
    state_->made.store(true, std::memory_order_release);
  }
  // `make` runs at most once successfully; it is released afterwards, and
  // with it whatever it holds (an open file, say).
  static Deferred later(std::function<T()> make) {
    Deferred deferred(Later{});
    deferred.state_->make = std::move(make);
    return deferred;
  }

  const T& operator*() const { return get(); }
  const T* operator->() const { return &get(); }
  // Made already (for memory accounting that must not make it).
  const T* ifMade() const { return made() ? &*state_->value : nullptr; }

private:
  struct Later {};
  explicit Deferred(Later) : state_(std::make_shared<State>()) {}

  struct State {
    tbb::collaborative_once_flag once;
    std::function<T()> make;
    std::optional<T> value;
    std::atomic<bool> made{false};
  };

  bool made() const { return state_->made.load(std::memory_order_acquire); }
  const T& get() const {
    if (!made()) {
      State& state = *state_;
      tbb::collaborative_call_once(state.once, [&state] {
        state.value.emplace(state.make());
        state.make = nullptr;
        state.made.store(true, std::memory_order_release);
      });
    }
    return *state_->value;
  }

  std::shared_ptr<State> state_;
};

} // namespace vlf
