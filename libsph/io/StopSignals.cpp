#include "io/StopSignals.hpp"

#include <csignal>

namespace sph {

namespace {
volatile std::sig_atomic_t requested = 0;
void (*previousInt)(int) = SIG_DFL;
void (*previousTerm)(int) = SIG_DFL;

extern "C" void onStopSignal(int signal) {
    requested = signal;
}
} // namespace

StopSignals::StopSignals() {
    requested = 0;
    previousInt = std::signal(SIGINT, onStopSignal);
    previousTerm = std::signal(SIGTERM, onStopSignal);
}

StopSignals::~StopSignals() {
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
}

int StopSignals::received() {
    return requested;
}

const char* StopSignals::name(int signal) {
    return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal";
}

} // namespace sph
