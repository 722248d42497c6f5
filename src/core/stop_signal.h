// SIGINT / SIGTERM as a request to stop: the first one sets a flag that the
// simulation loop reads at each tick boundary; a second ends the process at once with
// 128 + signal, after an optional async-signal-safe hook (a sweep's pool kills its workers
// there). A second one within 0.25 s of the first counts as the same request: `timeout` and a
// signal to the process group deliver one request twice. SIGUSR1 is a sweep pool asking its worker
// to stop: it only sets the flag.
#pragma once

#include <atomic>

namespace fb {

// Installs the handlers (no SA_RESTART: a blocking wait returns EINTR). Called again (in a
// forked worker) it clears the request and replaces the hook.
void InstallStopHandlers(void (*on_second_signal)() = nullptr);

// True once a stop was asked for.
const std::atomic<bool>& StopRequested();

// The signal that asked (SIGINT or SIGTERM; SIGTERM for a pool's SIGUSR1), 0 before.
int StopSignalNumber();

// "SIGINT" or "SIGTERM".
const char* StopSignalName();

}  // namespace fb
