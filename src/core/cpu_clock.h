// CPU time, as opposed to wall time: immune to what else loads the machine.
// The thread's alone (with LP_NUM_THREADS=0 llvmpipe rasterises on the
// calling thread, so it is the frame's whole cost) or the process's, every
// thread summed (llvmpipe's rasterizer threads included).
#pragma once
#include <time.h>

namespace tribbles {

inline double cpu_clock_ms(clockid_t clock) {
    timespec t;
    clock_gettime(clock, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}
inline double thread_cpu_ms() { return cpu_clock_ms(CLOCK_THREAD_CPUTIME_ID); }
inline double process_cpu_ms() { return cpu_clock_ms(CLOCK_PROCESS_CPUTIME_ID); }

} // namespace tribbles
