// POSIX implementation of the export folder: *at() calls on one folder descriptor.
#include "export/OutputFolder.h"

#include <seastate/core/common/Quoted.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/WriteError.h>

#include <cerrno>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace seastate::vis::detail {
namespace {

constexpr int kNewFileFlags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
constexpr mode_t kNewFileMode = 0644;

/// Six random letters and digits: a temporary name nobody can plant in advance.
std::string randomSuffix() {
    static constexpr char kAlphabet[] =
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    thread_local std::mt19937_64 generator{std::random_device{}()};
    std::string suffix(6, 'a');
    for (char& c : suffix) {
        c = kAlphabet[generator() % (sizeof kAlphabet - 1)];
    }
    return suffix;
}

} // namespace

std::string describeError(const std::string& what, const std::string& quotedPath, int error) {
    return what + " " + quotedPath + ": " + (error != 0 ? std::strerror(error) : "unknown error");
}

int writeAll(int fd, const char* data, std::size_t size) noexcept {
    while (size > 0) {
        const ssize_t written = ::write(fd, data, size);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            return errno;
        }
        data += written;
        size -= static_cast<std::size_t>(written);
    }
    return 0;
}

int writeAllAt(int fd, const char* data, std::size_t size, std::uint64_t offset) noexcept {
    while (size > 0) {
        const ssize_t written = ::pwrite(fd, data, size, static_cast<off_t>(offset));
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            return errno;
        }
        data += written;
        size -= static_cast<std::size_t>(written);
        offset += static_cast<std::uint64_t>(written);
    }
    return 0;
}

OutputFolder::OutputFolder(std::string path) : m_path(std::move(path)) {
    m_fd = ::open(m_path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (m_fd < 0) {
        throw WriteError(describeError("cannot open folder", core::quotePath(m_path), errno));
    }
}

OutputFolder::~OutputFolder() {
    ::close(m_fd);
}

std::string OutputFolder::describe(const std::string& name) const {
    return core::quotePath(m_path + "/" + name);
}

int OutputFolder::createTemporary(const std::string& name, std::string& temporary) const {
    // Someone who can write to the folder may have taken a name already: never reuse it.
    constexpr int kAttempts = 100;
    int error = 0;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        temporary = name + "." + randomSuffix() + ".tmp";
        const int fd = ::openat(m_fd, temporary.c_str(), kNewFileFlags, kNewFileMode);
        if (fd >= 0) {
            return fd;
        }
        error = errno;
        if (error != EEXIST) {
            break;
        }
    }
    throw WriteError(describeError("cannot create", describe(temporary), error));
}

void OutputFolder::rename(const std::string& from, const std::string& to) const {
    if (::renameat(m_fd, from.c_str(), m_fd, to.c_str()) != 0) {
        const int error = errno;
        removeQuietly(from);
        throw WriteError(
            describeError("cannot rename " + describe(from) + " to", describe(to), error));
    }
}

void OutputFolder::writeAtomically(const std::string& name, const std::string& content,
                                   bool durable) const {
    const int fd = writeAtomicallyKeepOpen(name, content, durable);
    if (::close(fd) != 0) {
        throw WriteError(describeError("cannot write", describe(name), errno));
    }
}

int OutputFolder::writeAtomicallyKeepOpen(const std::string& name, const std::string& content,
                                          bool durable) const {
    std::string temporary;
    const int fd = createTemporary(name, temporary);
    int error = writeAll(fd, content.data(), content.size());
    if (error == 0 && durable && ::fsync(fd) != 0) {
        error = errno;
    }
    if (error != 0) {
        ::close(fd);
        removeQuietly(temporary);
        throw WriteError(describeError("cannot write", describe(name), error));
    }
    try {
        rename(temporary, name);
    } catch (...) {
        ::close(fd);
        throw;
    }
    return fd;
}

void OutputFolder::sync(const std::string& name) const {
    const int fd = ::openat(m_fd, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        throw WriteError(describeError("cannot open", describe(name), errno));
    }
    struct stat status {};
    const bool regular = ::fstat(fd, &status) == 0 && S_ISREG(status.st_mode);
    // Something else took the name: never sync (or block on) it.
    int error = regular ? 0 : EINVAL;
    if (regular && ::fsync(fd) != 0) {
        error = errno;
    }
    ::close(fd);
    if (error != 0) {
        throw WriteError(describeError("cannot sync", describe(name), error));
    }
}

void OutputFolder::syncEntries() const noexcept {
    (void)::fsync(m_fd);
}

EntryKind OutputFolder::kind(const std::string& name) const noexcept {
    struct stat status {};
    if (::fstatat(m_fd, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) != 0) {
        return EntryKind::Missing;
    }
    return S_ISREG(status.st_mode) ? EntryKind::RegularFile : EntryKind::Other;
}

void OutputFolder::removeQuietly(const std::string& name) const noexcept {
    if (kind(name) == EntryKind::RegularFile) {
        (void)::unlinkat(m_fd, name.c_str(), 0);
    }
}

void OutputFolder::remove(const std::string& name) const {
    if (kind(name) == EntryKind::RegularFile && ::unlinkat(m_fd, name.c_str(), 0) != 0 &&
        errno != ENOENT) {
        throw WriteError(describeError("cannot remove", describe(name), errno));
    }
}

std::uint64_t OutputFolder::size(const std::string& name) const noexcept {
    struct stat status {};
    if (::fstatat(m_fd, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) != 0 ||
        !S_ISREG(status.st_mode)) {
        return 0;
    }
    return static_cast<std::uint64_t>(status.st_size);
}

std::vector<std::string> OutputFolder::list() const {
    // fdopendir takes the descriptor it is given: list through a copy, from the start.
    const int copy = ::openat(m_fd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    DIR* dir = copy >= 0 ? ::fdopendir(copy) : nullptr;
    if (dir == nullptr) {
        const int error = errno;
        if (copy >= 0) {
            ::close(copy);
        }
        throw WriteError(describeError("cannot read folder", core::quotePath(m_path), error));
    }
    std::vector<std::string> names;
    errno = 0;
    while (const dirent* entry = ::readdir(dir)) {
        const std::string name = entry->d_name;
        if (name != "." && name != "..") {
            names.push_back(name);
        }
    }
    const int error = errno;
    ::closedir(dir);
    if (error != 0) {
        throw WriteError(describeError("cannot read folder", core::quotePath(m_path), error));
    }
    return names;
}

bool folderExists(const std::string& directory) {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::file_status status = fs::status(directory, error);
    if (fs::exists(status)) {
        if (!fs::is_directory(status)) {
            throw NotAFolder("cannot write to " + core::quotePath(directory) +
                             ": it is not a folder");
        }
        return true;
    }
    if (fs::is_symlink(fs::symlink_status(directory, error))) {
        throw NotAFolder("cannot write to " + core::quotePath(directory) +
                         ": it is a symbolic link to nothing (a dangling link)");
    }
    return false;
}

void createFolder(const std::string& directory) {
    std::error_code error;
    if (!folderExists(directory) && !std::filesystem::create_directories(directory, error) &&
        error) {
        throw WriteError("cannot create folder " + core::quotePath(directory) + ": " +
                         error.message());
    }
}

std::vector<std::string> earlierFiles(const OutputFolder& folder, bool force,
                                      const std::function<bool(const std::string&)>& isOurs) {
    std::vector<std::string> files;
    bool other = false;
    for (const std::string& name : folder.list()) {
        if (!isOurs(name)) {
            other = true;
        } else if (folder.kind(name) == EntryKind::RegularFile) {
            files.push_back(name);
        } else if (folder.kind(name) != EntryKind::Missing) {
            throw ForeignFile(folder.describe(name) +
                              " is not a regular file; SeaState replaces only its own files: "
                              "move it away first");
        }
    }
    if ((other || !files.empty()) && !force) {
        throw DirectoryNotEmpty("output folder " + core::quotePath(folder.path()) +
                                " is not empty");
    }
    return files;
}

} // namespace seastate::vis::detail
