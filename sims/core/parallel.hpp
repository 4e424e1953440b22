#pragma once
// The in-process thread pool in its simplest form: run fn(i) for every i in [0, n) on
// `threads` threads. Work is handed out one index at a time, and each result must be
// written to its own index, so outcomes never depend on the thread count or the order.
#include <cstddef>
#include <functional>

namespace testbed {

// fn(index, worker) with worker in [0, threads). threads <= 1 runs inline. The first
// exception thrown by any call is rethrown after all threads have stopped.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t, int)>& fn);

}  // namespace testbed
