#include "core/stop_signal.h"

#include <unistd.h>

#include <csignal>
#include <ctime>
#include <initializer_list>

namespace fb {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
std::atomic<void (*)()> g_on_second{nullptr};
std::atomic<long long> g_first_ns{0};  // CLOCK_MONOTONIC of the first request

// A repeat within this time is the same request delivered twice: `timeout` and `kill -- -PGID`
// signal the process and then its process group, which holds the process too.
constexpr long long kSameRequestNs = 250'000'000;

long long MonotonicNs() {  // clock_gettime is async-signal-safe
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

extern "C" void OnStopSignal(int sig) {
  if (g_stop.load() && sig != SIGUSR1) {
    if (MonotonicNs() - g_first_ns.load() < kSameRequestNs) return;
    if (void (*hook)() = g_on_second.load()) hook();
    _exit(128 + sig);
  }
  int none = 0;
  g_signal.compare_exchange_strong(none, sig == SIGUSR1 ? SIGTERM : sig);
  if (!g_stop.load()) g_first_ns.store(MonotonicNs());
  g_stop.store(true);
}

}  // namespace

void InstallStopHandlers(void (*on_second_signal)()) {
  g_on_second.store(on_second_signal);
  g_signal.store(0);
  g_stop.store(false);
  struct sigaction sa = {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGUSR1}) sigaction(sig, &sa, nullptr);
}

const std::atomic<bool>& StopRequested() { return g_stop; }

int StopSignalNumber() { return g_signal.load(); }

const char* StopSignalName() { return g_signal.load() == SIGTERM ? "SIGTERM" : "SIGINT"; }

}  // namespace fb
