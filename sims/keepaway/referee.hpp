#pragma once
// The keepaway referee ([RS] KeepawayRef::analyse, spec section 4), run after movement
// every cycle: out first, then taken, then the turnover counter update.
#include <string_view>

#include "sims/keepaway/world.hpp"

namespace testbed::keepaway {

enum class EndCause { none, out, taken, limit };
std::string_view end_cause_name(EndCause c);

class Referee {
 public:
  explicit Referee(const Params& params) : params_(params) {}
  void reset() { counter_ = 0; }
  EndCause analyse(const World& world);
  int counter() const { return counter_; }

 private:
  Params params_;
  int counter_ = 0;
};

}  // namespace testbed::keepaway
