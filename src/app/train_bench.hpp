#pragma once
// testbed bench train: keepaway training's decisions per second against those of the
// hand-coded keepers in `keepaway eval`, on one thread, interleaved in the same run, so
// the ratio says what the evolutionary machinery (breeding, bidding, fitness sharing,
// checkpoints, logs) costs on top of the simulator (issue 4 target: ratio >= 0.8).
namespace testbed::cli {

int train_bench(int repeats, bool json);

}  // namespace testbed::cli
