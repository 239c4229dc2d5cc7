// Clocks for the stage timings: a wall-clock stopwatch, and this process's or this thread's CPU
// time. The one way the library and the tools measure time. O(1) (one clock read).
#pragma once

#include <chrono>
#include <ctime>

namespace meshbrep {

// Wall time since construction or the last restart(), in seconds.
class Stopwatch {
public:
    Stopwatch() : start_(std::chrono::steady_clock::now()) {}
    double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    // The seconds so far, and the stopwatch restarted from now.
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - start_).count();
        start_ = now;
        return s;
    }
    void restart() { start_ = std::chrono::steady_clock::now(); }

private:
    std::chrono::steady_clock::time_point start_;
};

inline double cpu_seconds_of(clockid_t clock) {
    timespec ts{};
    ::clock_gettime(clock, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
// CPU time of this process (all its threads) and of the calling thread, in seconds.
inline double cpu_now() { return cpu_seconds_of(CLOCK_PROCESS_CPUTIME_ID); }
inline double thread_cpu_now() { return cpu_seconds_of(CLOCK_THREAD_CPUTIME_ID); }

}  // namespace meshbrep
