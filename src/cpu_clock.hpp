// CPU clocks for the remesh timings: this process's CPU time (all its threads) and the calling
// thread's, in seconds. O(1) (one clock_gettime).
#pragma once

#include <ctime>

namespace meshbrep {

inline double cpu_seconds_of(clockid_t clock) {
    timespec ts{};
    ::clock_gettime(clock, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
inline double cpu_now() { return cpu_seconds_of(CLOCK_PROCESS_CPUTIME_ID); }
inline double thread_cpu_now() { return cpu_seconds_of(CLOCK_THREAD_CPUTIME_ID); }

}  // namespace meshbrep
