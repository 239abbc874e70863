// Starting oneTBB's workers while the input is read.
//
// A process's first parallel loop pays for oneTBB's start: it loads its allocator and
// looks for its resource-manager libraries, then makes its threads. That took 2.3-4.2 ms
// here, against 0.6 ms once started: about a fifth of a 5k-vertex surface's decimation and
// 4% of a 26k-vertex one's. Reading the input runs on one thread, so the start can go on
// beside it on another core instead of after it.
#pragma once

#include <thread>

#include <tbb/parallel_for.h>

namespace decimo::cli {

// Runs load() on this thread while oneTBB starts on another; returns what load returns.
template <class Load> auto with_workers_starting(Load&& load) {
    std::jthread start([] { tbb::parallel_for(0, 2, [](int) {}); }); // joined at return
    return load();
}

} // namespace decimo::cli
