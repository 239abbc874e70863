#include "io/load_progress.hpp"

namespace decimo {

namespace {
thread_local LoadProgress* installed = nullptr;

void check_cancel() {
    if (installed && installed->cancel) throw LoadCancelled();
}
} // namespace

ReportLoadProgress::ReportLoadProgress(LoadProgress& p) {
    installed = &p;
}

ReportLoadProgress::~ReportLoadProgress() {
    installed = nullptr;
}

void note_bytes(long long read, long long total) {
    if (!installed) return;
    installed->bytes_read = read;
    installed->bytes_total = total;
    check_cancel();
}

void note_stage(LoadProgress::Stage stage) {
    if (!installed) return;
    installed->stage = stage;
    check_cancel();
}

} // namespace decimo
