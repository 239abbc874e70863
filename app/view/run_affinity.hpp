// Keeps the drawing threads off the core a run's worker decimates on.
//
// With software OpenGL every frame is CPU work: llvmpipe rasterises on one thread per core,
// and the scheduler puts one of them on the worker's core, preempting it for each frame.
// A 100k-triangle surface run (70 ms) took 1.16-1.22x the CLI's time that way. While a run
// lasts, the worker gets one core to itself and everything else in the process (this
// thread, llvmpipe's rasterisers) the others; frames then take one core and stay at the
// paced rate, and the run takes 1.04-1.05x. Threads get their original affinity back when
// the run ends. With a single allowed core there is nothing to split.
#pragma once

#include <sched.h>
#include <thread>

namespace decimo::view {

struct RunAffinity {
    cpu_set_t original;
    bool split = false;
};

void keep_off_worker_core(std::thread& worker, RunAffinity& a);
void restore_affinity(RunAffinity& a);

} // namespace decimo::view
