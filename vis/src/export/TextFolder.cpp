// Text files into one folder with the export's rules (see TextFolder.h).
#include "export/OutputFolder.h"

#include <seastate/core/common/Quoted.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/TextFolder.h>
#include <seastate/vis/export/WriteError.h>

#include <algorithm>
#include <cerrno>
#include <functional>
#include <unistd.h>

namespace seastate::vis {
namespace {

void checkNames(const std::vector<std::string>& names) {
    for (const std::string& name : names) {
        if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
            throw std::invalid_argument("not a plain file name: " + core::quotePath(name));
        }
    }
}

/// The set's own names: the only entries force replaces.
std::function<bool(const std::string&)> ours(const std::vector<std::string>& names) {
    return [&names](const std::string& name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
}

} // namespace

void checkTextFolder(const std::string& directory, const std::vector<std::string>& names,
                     bool force) {
    checkNames(names);
    if (!detail::folderExists(directory)) {
        return;
    }
    const detail::OutputFolder folder(directory);
    (void)detail::earlierFiles(folder, force, ours(names));
}

void writeTextFolder(const std::string& directory, const std::vector<TextFile>& files, bool force,
                     bool durable) {
    std::vector<std::string> names;
    names.reserve(files.size());
    for (const TextFile& file : files) {
        names.push_back(file.name);
    }
    checkNames(names);
    detail::createFolder(directory);
    const detail::OutputFolder folder(directory);
    (void)detail::earlierFiles(folder, force, ours(names));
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
