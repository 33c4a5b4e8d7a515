// The signals that end a command's feed loop (`track`, `filter --connect`) as a readable
// event on a descriptor the loop polls (signalfd(2)), instead of killing the process: the
// loop ends the same way for each, and the command writes what it received.
#pragma once

#include <initializer_list>

namespace adsbtrack {

// Blocks `signals` in this thread (and SIGXFSZ when block_xfsz: a write past `ulimit -f`
// then fails with EFBIG, an error, instead of killing the process with its buffer
// unwritten) and returns a non-blocking signalfd that becomes readable when one arrives.
// Throws std::runtime_error when that fails.
int BlockStopSignals(std::initializer_list<int> signals, bool block_xfsz);

// The signal waiting on `stop_fd` (read from it, so no longer pending), or 0.
int StopSignal(int stop_fd);

// Unblocks `signals` again (after StopSignal has taken the one that stopped the loop): from
// then on they act as they did before BlockStopSignals.
void UnblockSignals(std::initializer_list<int> signals);

}  // namespace adsbtrack
