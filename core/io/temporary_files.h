// The temporaries this process is writing, removed when it is killed by a signal.
//
// AtomicFile registers each temporary while it exists. InstallTerminationHandlers (called by
// the executable at start, and by the first registration) installs handlers for every
// terminating signal a user or a resource limit sends: SIGINT, SIGTERM, SIGHUP, SIGPIPE,
// SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2, SIGXFSZ (`ulimit -f`) and SIGXCPU (`ulimit -t`). The
// handler unlinks every registered temporary (unlink is async-signal-safe; the slots are a
// fixed array of atomics, no allocation or lock in the handler), writes one line to standard
// error ("adsbtrack: terminated by SIGXFSZ; no partial output left"), and re-raises the signal
// with its default action, so the exit status is the signal's (128 + its number in a shell).
// A signal the caller ignores (nohup, SIGPIPE ignored by a parent) stays ignored, and one it
// already handles (Python's SIGINT, libFuzzer's SIGALRM) keeps its handler. At most
// kTemporarySlots temporaries are tracked at once; beyond that they are still removed on
// every normal path (AtomicFile's destructor), only not on a signal.
#pragma once

#include <string>

namespace adsbtrack {

constexpr int kTemporarySlots = 256;

// Installs the handlers above (once; later calls do nothing).
void InstallTerminationHandlers();

// Returns the slot index, or -1 when every slot is taken (or the path is too long).
int RegisterTemporaryFile(const std::string& path);
// Frees a slot returned by RegisterTemporaryFile (no-op for -1).
void UnregisterTemporaryFile(int slot);

// A new file $TMPDIR/adsbtrack-STEM.PID.N (else /tmp), opened O_RDWR and unlinked at once
// (registered meanwhile, so a signal between the two removes it): no exit, not even
// SIGKILL, leaves it behind. Returns its descriptor (the caller closes it); throws
// std::runtime_error "WHAT: cannot create PATH: REASON".
int OpenAnonymousTemporary(const std::string& stem, const std::string& what);

}  // namespace adsbtrack
