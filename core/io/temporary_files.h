// The temporaries this process is writing, removed when it is killed by a signal.
//
// AtomicFile registers each temporary while it exists. The first registration installs
// handlers for SIGINT, SIGTERM, SIGHUP and SIGPIPE that unlink every registered temporary
// (unlink is async-signal-safe; the slots are a fixed array of atomics, no allocation or
// lock in the handler) and then re-raise the signal with its default action, so the
// process ends as it would have, without leaving `out.csv.tmp.*` behind. At most
// kTemporarySlots temporaries are tracked at once; beyond that they are still removed on
// every normal path (AtomicFile's destructor), only not on a signal.
#pragma once

#include <string>

namespace adsbtrack {

constexpr int kTemporarySlots = 256;

// Returns the slot index, or -1 when every slot is taken (or the path is too long).
int RegisterTemporaryFile(const std::string& path);
// Frees a slot returned by RegisterTemporaryFile (no-op for -1).
void UnregisterTemporaryFile(int slot);

}  // namespace adsbtrack
