// A fresh private folder for one test's files (mkdtemp: mode 0700, a name no other run can
// guess), removed with everything in it at the end.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace seastate::test {

/// A fresh folder of its own under the system temporary folder, removed at the end.
struct TempDir {
    TempDir() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "seastate-test-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) {
            throw std::runtime_error("mkdtemp " + pattern + ": " + std::strerror(errno));
        }
        path = pattern;
    }
    ~TempDir() {
        std::error_code error;
        std::filesystem::remove_all(path, error);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    TempDir(TempDir&&) = delete;
    TempDir& operator=(TempDir&&) = delete;
    /// The path of `name` inside the folder.
    std::string operator/(const std::string& name) const { return path + "/" + name; }
    std::string path;
};

} // namespace seastate::test
