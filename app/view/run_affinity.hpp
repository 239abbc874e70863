// Keeps the drawing threads off the core a run's worker decimates on.
//
// With software OpenGL every frame is CPU work: llvmpipe rasterises on one thread per core,
// and the scheduler puts one of them on the worker's core, preempting it for each frame.
// A 100k-triangle surface run (70 ms) took 1.16-1.22x the CLI's time that way. While a run
// lasts, the worker keeps the core it started on (the one the scheduler found free, so two
// viewers' workers do not pile onto one core) and everything else in the process (the
// window's thread, llvmpipe's rasterisers) gets the others; frames then take those cores
// and stay at the paced rate, and the run takes 1.04-1.05x. Threads get their original
// affinity back when the run ends. With a single allowed core there is nothing to split.
#pragma once

#include <sched.h>

namespace decimo::view {

struct RunAffinity {
    cpu_set_t original;
    bool split = false;
};

// Called by the worker itself as it starts.
void keep_others_off_this_core(RunAffinity& a);
// Called once the worker has been joined.
void restore_affinity(RunAffinity& a);

} // namespace decimo::view
