// The error every SeaState writer throws when a file cannot be written completely.
#pragma once

#include <stdexcept>

namespace seastate::vis {

/// A file could not be created, written, synced or renamed (unwritable folder, full disk, file-size
/// limit, I/O error). The message names the file and the reason. Whatever was committed before
/// stays valid; the failed file's temporary is removed.
class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace seastate::vis
