#pragma once
// One caller at a time, refusing rather than waiting: an object stepped from Python (an
// environment that releases the GIL while its episodes run) takes one call at a time, and
// a second thread that calls it meanwhile gets an error that names the object, never a
// crash, a hang or a half-stepped state.
#include <atomic>
#include <stdexcept>
#include <string>

namespace testbed {

class ExclusiveUse {
 public:
  // Held for the length of one call.
  class Hold {
   public:
    explicit Hold(std::atomic<bool>& busy) : busy_(&busy) {}
    Hold(const Hold&) = delete;
    Hold& operator=(const Hold&) = delete;
    ~Hold() { busy_->store(false, std::memory_order_release); }

   private:
    std::atomic<bool>* busy_;
  };

  // Throws std::runtime_error("`what` is in use by another thread") while another call
  // holds it.
  [[nodiscard]] Hold enter(const char* what) {
    if (busy_.exchange(true, std::memory_order_acquire))
      throw std::runtime_error(std::string(what) +
                               " is in use by another thread (it takes one call at a time)");
    return Hold(busy_);
  }

 private:
  std::atomic<bool> busy_{false};
};

}  // namespace testbed
