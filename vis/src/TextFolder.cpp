// Text files into one folder with the export's rules (see TextFolder.h).
#include "OutputFolder.h"

#include <seastate/core/Quoted.h>
#include <seastate/vis/ExportWriter.h>
#include <seastate/vis/TextFolder.h>
#include <seastate/vis/WriteError.h>

#include <cerrno>
#include <filesystem>
#include <unistd.h>

namespace seastate::vis {
namespace {

namespace fs = std::filesystem;

/// Whether the folder exists; throws NotAFolder when the path names something else.
bool existingFolder(const std::string& directory) {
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
                         ": it is a symbolic link to nothing");
    }
    return false;
}

void checkNames(const std::vector<std::string>& names) {
    for (const std::string& name : names) {
        if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
            throw std::invalid_argument("not a plain file name: " + core::quotePath(name));
        }
    }
}

void checkOpenFolder(const detail::OutputFolder& folder, const std::vector<std::string>& names,
                     bool force) {
    for (const std::string& name : names) {
        const detail::EntryKind kind = folder.kind(name);
        if (kind == detail::EntryKind::Other) {
            throw ForeignFile(folder.describe(name) +
                              " is not a regular file; SeaState replaces only its own files: "
                              "move it away first");
        }
    }
    if (!force && !folder.list().empty()) {
        throw DirectoryNotEmpty("output folder " + core::quotePath(folder.path()) +
                                " is not empty");
    }
}

} // namespace

void checkTextFolder(const std::string& directory, const std::vector<std::string>& names,
                     bool force) {
    checkNames(names);
    if (!existingFolder(directory)) {
        return;
    }
    const detail::OutputFolder folder(directory);
    checkOpenFolder(folder, names, force);
}

void writeTextFolder(const std::string& directory, const std::vector<TextFile>& files, bool force,
                     bool durable) {
    std::vector<std::string> names;
    names.reserve(files.size());
    for (const TextFile& file : files) {
        names.push_back(file.name);
    }
    checkNames(names);
    if (!existingFolder(directory)) {
        std::error_code error;
        if (!fs::create_directories(directory, error) && error) {
            throw WriteError("cannot create folder " + core::quotePath(directory) + ": " +
                             error.message());
        }
    }
    const detail::OutputFolder folder(directory);
    checkOpenFolder(folder, names, force);
    std::vector<std::string> temporaries;
    try {
        for (const TextFile& file : files) {
            std::string temporary;
            const int fd = folder.createTemporary(file.name, temporary);
            temporaries.push_back(temporary);
            int error = detail::writeAll(fd, file.content.data(), file.content.size());
            if (error == 0 && durable && ::fsync(fd) != 0) {
                error = errno;
            }
            if (::close(fd) != 0 && error == 0) {
                error = errno;
            }
            if (error != 0) {
                throw WriteError(
                    detail::describeError("cannot write", folder.describe(file.name), error));
            }
        }
    } catch (...) {
        for (const std::string& temporary : temporaries) {
            folder.removeQuietly(temporary);
        }
        throw;
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        try {
            folder.rename(temporaries[i], files[i].name);
        } catch (...) {
            for (std::size_t j = i + 1; j < files.size(); ++j) {
                folder.removeQuietly(temporaries[j]);
            }
            throw;
        }
    }
    if (durable) {
        folder.syncEntries();
    }
}

} // namespace seastate::vis
