#include "core/Log.h"

#include "core/Error.h"

#include <unistd.h>

namespace tfsph {

Log& Log::instance() {
    static Log log;
    return log;
}

Log::Log() : terminal_(isatty(STDOUT_FILENO) != 0) {}

Log::~Log() {
    if (file_) std::fclose(file_);
}

void Log::open(const std::string& path, bool append) {
    if (file_) std::fclose(file_);
    file_ = std::fopen(path.c_str(), append ? "a" : "w");
    if (!file_) runError("cannot write the log file {}", path);
}

void Log::write(const std::string& line) {
    endProgress();
    if (!quiet_) {
        std::fputs(line.c_str(), stdout);
        std::fputc('\n', stdout);
        std::fflush(stdout);
    }
    writeFileOnly(line);
}

void Log::writeFileOnly(const std::string& line) {
    if (!file_) return;
    std::fputs(line.c_str(), file_);
    std::fputc('\n', file_);
    std::fflush(file_);
}

void Log::progress(const std::string& line) {
    if (quiet_) return;
    if (terminal_) {
        fmt::print("\r{}\x1b[K", line);
        std::fflush(stdout);
        progressShown_ = true;
    } else {
        write(line);
    }
}

void Log::endProgress() {
    if (progressShown_) {
        std::fputc('\n', stdout);
        progressShown_ = false;
    }
}

} // namespace tfsph
