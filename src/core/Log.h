#pragma once
// The run log: every message goes to the terminal and to log.<app> in the case directory.

#include <fmt/format.h>

#include <cstdio>
#include <string>

namespace tfsph {

class Log {
public:
    static Log& instance();
    /// Opens `path` (truncating it, or appending to it for a resumed run); until then messages
    /// go to the terminal only.
    void open(const std::string& path, bool append = false);
    void setQuiet(bool quiet) { quiet_ = quiet; }
    void write(const std::string& line);
    /// To the log file only (messages already shown on the terminal by other means).
    void writeFileOnly(const std::string& line);
    /// The progress line: overwritten in place on a terminal (and then not copied to the log
    /// file); a plain line in both when the output is not a terminal.
    void progress(const std::string& line);
    void endProgress();
    bool terminal() const { return terminal_; }
    ~Log();

private:
    Log();
    std::FILE* file_ = nullptr;
    bool terminal_ = false;
    bool quiet_ = false;
    bool progressShown_ = false;
};

template <class... Args> void info(fmt::format_string<Args...> f, Args&&... args) {
    Log::instance().write(fmt::format(f, std::forward<Args>(args)...));
}

} // namespace tfsph
