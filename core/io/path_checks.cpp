#include "io/path_checks.hpp"

#include "io/input_error.hpp"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace decimo {

namespace {

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    return "a special file";
}

std::string directory_of(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

} // namespace

void require_input_file(const std::string& path) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0)
        throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
    if (!S_ISREG(st.st_mode)) throw InputError(path, std::string("is ") + kind_of(st.st_mode));
    if (access(path.c_str(), R_OK) != 0)
        throw InputError(path, std::string("cannot read: ") + std::strerror(errno));
}

void require_output_path(const std::string& path) {
    if (path.empty()) throw InputError(path, "empty output path");
    struct stat st;
    if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw InputError(path, "output is a directory");
    const std::string dir = directory_of(path);
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw InputError(path, "output directory " + dir + " does not exist");
    if (access(dir.c_str(), W_OK | X_OK) != 0)
        throw InputError(path, "output directory " + dir + " is not writable");
}

} // namespace decimo
