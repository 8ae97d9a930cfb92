// libFuzzer target for the command line's argument handling, in process: the input is an argument
// vector, one argument per line. Any input must end with an exit status and never crash, hang or
// throw. `run` is the only subcommand that writes files, so inputs naming it are skipped: the
// fuzzer must never write anywhere. Inputs that ask for long but legitimate work (up to the caps:
// 1e7 spectrum samples take 12 s and 1 GB, 1e7 transition steps 30 s) are skipped too, so that a
// 10 s timeout means a hang; the bad-input battery checks the caps themselves.
#include <seastate/app/cli/Cli.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

namespace {

/// Swallows everything written to it.
class NullBuffer : public std::streambuf {
protected:
    int overflow(int c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

std::string lowered(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

/// True when `args` ask for more than about a second of work: many samples, a long time span
/// or a small time step ("--opt value" or "--opt=value").
bool asksForLongWork(const std::vector<std::string>& args) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string option = args[i];
        std::string value = i + 1 < args.size() ? args[i + 1] : std::string();
        const std::size_t equals = option.find('=');
        if (equals != std::string::npos) {
            value = option.substr(equals + 1);
            option.resize(equals);
        }
        const double number = std::strtod(value.c_str(), nullptr);
        if (std::isnan(number)) {
            continue;
        }
        const double magnitude = std::abs(number);
        if ((option == "--samples" && magnitude > 1e5) ||
            ((option == "--duration" || option == "--at") && magnitude > 1e3) ||
            (option == "--dt" && magnitude > 0.0 && magnitude < 1e-2)) {
            return true;
        }
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    constexpr std::size_t kMaxArgs = 64;
    std::vector<std::string> args{"seastate"};
    std::string current;
    for (std::size_t i = 0; i < size; ++i) {
        const char c = static_cast<char>(data[i]);
        if (c == '\n') {
            args.push_back(current);
            current.clear();
        } else if (c != '\0') { // argv strings cannot hold NUL
            current += c;
        }
    }
    if (!current.empty()) {
        args.push_back(current);
    }
    if (args.size() > kMaxArgs) {
        return 0;
    }
    for (const std::string& arg : args) {
        if (lowered(arg).find("run") == 0) {
            return -1; // writes files (and "-1" keeps such inputs out of the corpus)
        }
    }
    if (asksForLongWork(args)) {
        return -1;
    }
    std::vector<const char*> argv;
    for (const std::string& arg : args) {
        argv.push_back(arg.c_str());
    }
    argv.push_back(nullptr);

    static NullBuffer nullBuffer;
    std::ostream null(&nullBuffer);
    std::streambuf* const coutBuffer = std::cout.rdbuf(&nullBuffer);
    const int status =
        seastate::app::runCli(static_cast<int>(args.size()), argv.data(), null, null);
    std::cout.rdbuf(coutBuffer);
    if (status < 0 || status > 255) {
        std::abort(); // not an exit status
    }
    return 0;
}
