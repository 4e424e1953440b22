// ExclusiveUse: two threads calling one object get one call at a time; the refused caller
// is told why, and the object is free again after every call, thrown or not.
#include "core/exclusive_use.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace testbed {
namespace {

TEST(ExclusiveUse, ASecondCallerIsRefusedByNameWhileTheFirstHoldsIt) {
  ExclusiveUse use;
  {
    const ExclusiveUse::Hold hold = use.enter("this environment");
    try {
      (void)use.enter("this environment");
      FAIL() << "a second caller entered";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()),
                "this environment is in use by another thread (it takes one call at a time)");
    }
  }
  // Released: the next call enters, and after a throw inside a call too.
  try {
    const ExclusiveUse::Hold hold = use.enter("x");
    throw std::logic_error("inside");
  } catch (const std::logic_error&) {
  }
  EXPECT_NO_THROW((void)use.enter("x"));
}

// Two threads, 20 000 calls each, on one object whose state a concurrent call would
// corrupt (a non-atomic counter that must read 0 on entry and be put back to 0): every
// call either ran alone or was refused, and the refusals plus the calls add up.
TEST(ExclusiveUse, TwoThreadsNeverHoldItAtOnce) {
  ExclusiveUse use;
  int inside = 0;  // guarded by `use` alone
  std::atomic<long> ran{0}, refused{0}, overlapped{0};
  auto caller = [&] {
    for (int i = 0; i < 20000; ++i) {
      try {
        const ExclusiveUse::Hold hold = use.enter("the object");
        if (inside++ != 0) ++overlapped;
        --inside;
        ++ran;
      } catch (const std::runtime_error&) {
        ++refused;
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) threads.emplace_back(caller);
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(overlapped.load(), 0);
  EXPECT_EQ(ran.load() + refused.load(), 40000);
  EXPECT_GT(ran.load(), 0);
  EXPECT_EQ(inside, 0);
}

}  // namespace
}  // namespace testbed
