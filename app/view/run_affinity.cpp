#include "run_affinity.hpp"

#include <cstdlib>
#include <dirent.h>
#include <unistd.h>

namespace decimo::view {

namespace {

// Every thread of this process, including those llvmpipe started.
template <class F> void for_each_thread(F f) {
    DIR* dir = opendir("/proc/self/task");
    if (!dir) return;
    while (const dirent* e = readdir(dir))
        if (e->d_name[0] != '.') f(static_cast<pid_t>(std::atoi(e->d_name)));
    closedir(dir);
}

} // namespace

void keep_others_off_this_core(RunAffinity& a) {
    if (a.split || sched_getaffinity(0, sizeof a.original, &a.original) != 0) return;
    const int here = sched_getcpu();
    if (CPU_COUNT(&a.original) < 2 || here < 0 || !CPU_ISSET(here, &a.original)) return;
    cpu_set_t others = a.original, own;
    CPU_CLR(here, &others);
    CPU_ZERO(&own);
    CPU_SET(here, &own);
    const pid_t self = gettid();
    for_each_thread([&](pid_t tid) {
        if (tid == self)
            sched_setaffinity(tid, sizeof own, &own);
        else
            sched_setaffinity(tid, sizeof others, &others);
    });
    a.split = true;
}

void restore_affinity(RunAffinity& a) {
    if (!a.split) return;
    for_each_thread([&](pid_t tid) { sched_setaffinity(tid, sizeof a.original, &a.original); });
    a.split = false;
}

} // namespace decimo::view
