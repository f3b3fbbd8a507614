#pragma once
// Errors the user can act on: every message says where (file:line) and what is allowed.

#include <fmt/format.h>
#include <stdexcept>
#include <string>

namespace tfsph {

/// An error in the user's input (case dictionaries, geometry, plugins).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A failure during a run (instability, escaped particle, I/O).
class RunError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A run stopped on request (SIGINT/SIGTERM) after writing a checkpoint; exits 128 + signal.
class Interrupted : public std::runtime_error {
public:
    Interrupted(const std::string& message, int signal)
        : std::runtime_error(message), signal_(signal) {}
    int signal() const { return signal_; }

private:
    int signal_;
};

template <class... Args>
[[noreturn]] void inputError(fmt::format_string<Args...> f, Args&&... args) {
    throw InputError(fmt::format(f, std::forward<Args>(args)...));
}

template <class... Args> [[noreturn]] void runError(fmt::format_string<Args...> f, Args&&... args) {
    throw RunError(fmt::format(f, std::forward<Args>(args)...));
}

} // namespace tfsph
