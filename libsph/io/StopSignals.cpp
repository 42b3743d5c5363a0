#include "io/StopSignals.hpp"

#include <csignal>
#include <iterator>

namespace sph {

namespace {
volatile std::sig_atomic_t requested = 0;
// The signals that end a run with a last write: Ctrl-C, kill, a closed terminal, the user
// signals and an alarm (whose default would end the process at once, leaving no last time
// directory, or a .tmp), unless the run was started ignoring them.
constexpr int stopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGUSR1, SIGUSR2, SIGALRM};
void (*previous[std::size(stopSignals)])(int) = {};

extern "C" void onStopSignal(int signal) {
    requested = signal;
}
} // namespace

StopSignals::StopSignals() {
    requested = 0;
    for (std::size_t k = 0; k < std::size(stopSignals); ++k) {
        previous[k] = std::signal(stopSignals[k], onStopSignal);
        // One the run was started ignoring stays ignored: nohup's SIGHUP must not stop it.
        if (previous[k] == SIG_IGN) std::signal(stopSignals[k], SIG_IGN);
    }
}

StopSignals::~StopSignals() {
    for (std::size_t k = 0; k < std::size(stopSignals); ++k)
        std::signal(stopSignals[k], previous[k]);
}

int StopSignals::received() {
    return requested;
}

const char* StopSignals::name(int signal) {
    switch (signal) {
    case SIGINT:
        return "SIGINT";
    case SIGTERM:
        return "SIGTERM";
    case SIGHUP:
        return "SIGHUP";
    case SIGUSR1:
        return "SIGUSR1";
    case SIGUSR2:
        return "SIGUSR2";
    case SIGALRM:
        return "SIGALRM";
    default:
        return "a signal";
    }
}

} // namespace sph
