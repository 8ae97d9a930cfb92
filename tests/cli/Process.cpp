// fork/exec of the seastate executable with redirections and limits.
#include "Process.h"

#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <grp.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace seastate::test {

namespace {

void redirect(const std::string& path, int fd) {
    const int file =
        ::open(path.empty() ? "/dev/null" : path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (file >= 0) {
        ::dup2(file, fd);
        ::close(file);
    }
}

} // namespace

pid_t startSeastate(const std::vector<std::string>& arguments, const ProcessOptions& options) {
    std::vector<std::string> argv{SEASTATE_EXECUTABLE};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    const pid_t child = ::fork();
    if (child != 0) {
        return child;
    }
    redirect(options.stdoutPath, STDOUT_FILENO);
    redirect(options.stderrPath, STDERR_FILENO);
    if (options.fileSizeLimit != RLIM_INFINITY) {
        std::signal(SIGXFSZ, SIG_IGN); // inherited through exec: writes fail with EFBIG instead
        const rlimit limit{options.fileSizeLimit, options.fileSizeLimit};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    std::vector<char*> raw;
    raw.reserve(argv.size() + 1);
    for (std::string& a : argv) {
        raw.push_back(a.data());
    }
    raw.push_back(nullptr);
    if (options.asNobody && ::geteuid() == 0) {
        // The build tree may lie where nobody cannot go (under /root, mode 700): the executable is
        // opened while still root and run from that descriptor.
        const int executable = ::open(raw[0], O_RDONLY | O_CLOEXEC);
        if (executable < 0 || ::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 ||
            ::setuid(65534) != 0) {
            ::_exit(126);
        }
        ::fexecve(executable, raw.data(), environ);
        ::_exit(127);
    }
    ::execv(raw[0], raw.data());
    ::_exit(127);
}

int waitExit(pid_t child, long* peakKiB) {
    int status = 0;
    struct rusage usage {};
    if (child < 0 || ::wait4(child, &status, 0, &usage) != child) {
        return -1;
    }
    if (peakKiB != nullptr) {
        *peakKiB = usage.ru_maxrss;
    }
    if (WIFEXITED(status)) {
        return WEXITSTATUS(status);
    }
    return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

int runSeastate(const std::vector<std::string>& arguments, std::string& out, std::string& err,
                ProcessOptions options) {
    static int calls = 0;
    const std::string base =
        "/tmp/seastate-run-test-" + std::to_string(::getpid()) + "-" + std::to_string(++calls);
    options.stdoutPath = base + ".out";
    options.stderrPath = base + ".err";
    const int status = waitExit(startSeastate(arguments, options));
    out = readFile(options.stdoutPath);
    err = readFile(options.stderrPath);
    ::unlink(options.stdoutPath.c_str());
    ::unlink(options.stderrPath.c_str());
    return status;
}

} // namespace seastate::test
