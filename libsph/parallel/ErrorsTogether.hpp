#pragma once
// An input error found by some processes of a parallel run only (each checks its own part of
// the case, or of a restart's time), raised by all of them together: the others would wait
// in the next collective for the ones that stopped.

#include "core/Error.hpp"
#include "parallel/Communicator.hpp"

#include <optional>
#include <string>

namespace sph {

/// `what()`, whose InputError may be raised on some processes only: raised on every process,
/// the lowest rank's, with its file, line, key and message.
template <class Fn> void inputErrorsTogether(const Communicator& comm, Fn&& what) {
    if (!comm.parallel()) return what();
    std::optional<std::string> failed;
    try {
        what();
    } catch (const InputError& e) {
        failed = e.file() + '\n' + std::to_string(e.line()) + '\n' + e.key() + '\n' + e.message();
    }
    if (const auto e = comm.firstError(failed)) {
        const std::size_t a = e->find('\n'), b = e->find('\n', a + 1), c = e->find('\n', b + 1);
        throw InputError(e->substr(0, a), std::stoi(e->substr(a + 1, b - a - 1)),
                         e->substr(b + 1, c - b - 1), e->substr(c + 1));
    }
}

} // namespace sph
