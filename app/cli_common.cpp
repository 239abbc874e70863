#include "cli_common.hpp"

#include <cstdio>
#include <sys/stat.h>
#include <unistd.h>

namespace decimo::cli {

void error_line(const std::string& message) {
    std::fprintf(stderr, "decimo: %s\n", message.c_str());
}

Progress::Progress(bool quiet) : enabled_(!quiet && isatty(STDERR_FILENO)) {}

void Progress::update(long long done, long long total) {
    if (!enabled_ || total <= 0) return;
    int pct = static_cast<int>(100.0 * done / total);
    if (pct > 100) pct = 100;
    if (pct == last_) return;
    last_ = pct;
    char bar[41];
    int fill = pct * 40 / 100;
    for (int i = 0; i < 40; ++i)
        bar[i] = i < fill ? '#' : '.';
    bar[40] = 0;
    std::fprintf(stderr, "\r[%s] %3d%% %lld/%lld", bar, pct, done, total);
    std::fflush(stderr);
}

void Progress::finish() {
    if (enabled_ && last_ >= 0) std::fprintf(stderr, "\n");
}

bool same_file(const std::string& a, const std::string& b) {
    struct stat sa, sb;
    if (stat(a.c_str(), &sa) != 0 || stat(b.c_str(), &sb) != 0) return false;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

} // namespace decimo::cli
