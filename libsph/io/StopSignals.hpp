#pragma once
// SIGINT, SIGTERM, SIGHUP, SIGUSR1, SIGUSR2 and SIGALRM ask a run to stop cleanly: the time
// loop finishes its step, writes a time directory and the series file, and ends (a signal the
// run was started ignoring, as nohup's SIGHUP, stays ignored). While a StopSignals object lives,
// the handlers are installed; the previous ones come back when it is destroyed.
//
// A signal handler receives no context, so the request is the one piece of process-wide state
// in sphFoam: a std::sig_atomic_t the handler sets and the loop reads.

namespace sph {

class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    /// The signal that asked to stop (one of those above), or 0.
    static int received();
    static const char* name(int signal);
};

} // namespace sph
