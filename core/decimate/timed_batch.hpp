// A batch of decimation steps bounded by time, for callers that must hand control back
// (the viewer's run thread, its frame slice) without reading the clock every step.
#pragma once

#include <chrono>

namespace decimo {

// Calls step() until it returns true (nothing more to do) or about `seconds` have passed;
// the clock is read every 32 calls. Returns whether step() said it was over.
template <class Step> bool timed_batch(double seconds, Step&& step) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int done = 1;; ++done) {
        if (step()) return true;
        if (done % 32 == 0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > seconds)
            return false;
    }
}

} // namespace decimo
