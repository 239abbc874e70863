#include "run_affinity.hpp"

#include <cstdlib>
#include <dirent.h>
#include <pthread.h>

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

void keep_off_worker_core(std::thread& worker, RunAffinity& a) {
    if (a.split || sched_getaffinity(0, sizeof a.original, &a.original) != 0) return;
    if (CPU_COUNT(&a.original) < 2) return;
    int worker_cpu = -1;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &a.original)) worker_cpu = c;
    cpu_set_t others = a.original, own;
    CPU_CLR(worker_cpu, &others);
    CPU_ZERO(&own);
    CPU_SET(worker_cpu, &own);
    for_each_thread([&](pid_t tid) { sched_setaffinity(tid, sizeof others, &others); });
    pthread_setaffinity_np(worker.native_handle(), sizeof own, &own);
    a.split = true;
}

void restore_affinity(RunAffinity& a) {
    if (!a.split) return;
    for_each_thread([&](pid_t tid) { sched_setaffinity(tid, sizeof a.original, &a.original); });
    a.split = false;
}

} // namespace decimo::view
