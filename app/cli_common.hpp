// Helpers shared by the decimo subcommands: error reporting, progress bar, exit codes.
#pragma once

#include <string>

namespace decimo::cli {

enum Exit { kOk = 0, kFailed = 1, kBadInput = 2 };

// "decimo: <message>" on stderr, one line.
void error_line(const std::string& message);

// A progress bar on stderr, drawn only when stderr is a terminal and not --quiet.
class Progress {
  public:
    explicit Progress(bool quiet);
    void update(long long done, long long total);
    void finish();

  private:
    bool enabled_;
    int last_ = -1;
};

bool same_file(const std::string& a, const std::string& b);

} // namespace decimo::cli
