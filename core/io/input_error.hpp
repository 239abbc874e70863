// The one exception type for bad input: it names the file and the problem, and the CLI
// turns it into a one-line message and exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace decimo {

class InputError : public std::runtime_error {
  public:
    InputError(const std::string& file, const std::string& problem)
        : std::runtime_error(file + ": " + problem), file_(file), problem_(problem) {}
    const std::string& file() const { return file_; }
    const std::string& problem() const { return problem_; }

  private:
    std::string file_, problem_;
};

} // namespace decimo
