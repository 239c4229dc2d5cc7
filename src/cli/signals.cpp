#include "cli/signals.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstring>

#include "io/read/file_bytes.hpp"

namespace meshbrep::cli {

namespace {

void say(const char* s) {
    for (std::size_t n = std::strlen(s); n > 0;) {
        const ssize_t w = ::write(STDERR_FILENO, s, n);
        if (w <= 0) return;
        s += w, n -= static_cast<std::size_t>(w);
    }
}

// Async-signal-safe: write(2) and _exit only.
extern "C" void on_sigbus(int, siginfo_t*, void*) {
    const char* path = io::mapped_file_path();
    say("meshbrep: error: ");
    if (path) {
        say(path);
        say(": the file shrank while it was being read (changed by another program?)\n");
    } else {
        say("bus error (SIGBUS)\n");
    }
    ::_exit(1);
}

}  // namespace

void install_mapped_file_guard() {
    struct sigaction sa {};
    sa.sa_sigaction = on_sigbus;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGBUS, &sa, nullptr);
}

}  // namespace meshbrep::cli
