// How far a load has come and a way to stop it, for a viewer that loads on a worker
// thread: the readers report the bytes read and the stage (reading, parsing, then
// building the mesh) to the LoadProgress installed on their thread, and stop with LoadCancelled at
// the next check once it is cancelled. Without one installed, the checks cost a null test.
#pragma once

#include <atomic>
#include <stdexcept>

namespace decimo {

struct LoadProgress {
    enum Stage { Reading, Parsing, Building };
    std::atomic<long long> bytes_read{0}, bytes_total{0};
    std::atomic<int> stage{Reading};
    std::atomic<bool> cancel{false};
};

struct LoadCancelled : std::runtime_error {
    LoadCancelled() : std::runtime_error("load cancelled") {}
};

// Installs p for loads on this thread while it lives.
class ReportLoadProgress {
  public:
    explicit ReportLoadProgress(LoadProgress& p);
    ~ReportLoadProgress();
    ReportLoadProgress(const ReportLoadProgress&) = delete;
    ReportLoadProgress& operator=(const ReportLoadProgress&) = delete;
};

// For the readers. Each throws LoadCancelled if the installed progress was cancelled.
void note_bytes(long long read, long long total);
void note_stage(LoadProgress::Stage stage);

} // namespace decimo
