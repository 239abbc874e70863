// Small helpers shared by the benchmarks.
#pragma once

#include <algorithm>
#include <cstdio>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace decimo::bench {

inline double peak_rss_mb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;
}

// Runs f in a forked child, so each case's peak RSS is its own.
template <class F> void in_child(F f) {
    std::fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        f();
        std::fflush(stdout);
        _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
}

// One row of the parallel-rounds table: `run(order_rounds, threads)` decimates a fresh copy
// of the case's mesh and returns {seconds, removals made in parallel parts, a digest of the
// result}. The three ways run alternately, `reps` times, so they see the same machine load;
// medians are printed.
struct RoundsRun {
    double seconds;
    long long removed, parallel_removed;
    size_t digest;
};
template <class Run> void rounds_row(const char* name, int reps, int threads, Run run) {
    std::vector<double> queue, one, many;
    RoundsRun r1{}, rn{};
    for (int r = 0; r < reps; ++r) {
        queue.push_back(run(false, 1).seconds);
        r1 = run(true, 1);
        one.push_back(r1.seconds);
        rn = run(true, threads);
        many.push_back(rn.seconds);
    }
    auto median = [](std::vector<double>& v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    const double q = median(queue), a = median(one), b = median(many);
    std::printf("| %s | %lld | %.3f | %.3f | %.3f | %.2fx | %.2fx | %.1f%% | %s |\n", name,
                rn.removed, q, a, b, a / b, q / b,
                rn.removed ? 100.0 * static_cast<double>(rn.parallel_removed) / rn.removed : 0.0,
                r1.digest == rn.digest ? "yes" : "NO");
}

// `baseline`: what the one-at-a-time run is called (the queue, or the greedy order).
inline void rounds_header(int threads, const char* baseline) {
    std::printf("| case | removed | %s s | rounds 1 thread s | rounds %d threads s | speed-up "
                "vs 1 thread | vs %s | removed in parts | same result |\n"
                "|---|---|---|---|---|---|---|---|---|\n",
                baseline, threads, baseline);
}

} // namespace decimo::bench
