// Write-to-temporary-then-rename helpers, so a reader never sees a half-written file.
#pragma once

#include <string>

namespace seastate::vis::detail {

/// The temporary name a file is written under before it is renamed: "<path>.tmp" (same folder,
/// so the rename is atomic).
std::string temporaryPath(const std::string& path);

/// Flushes a written file to the disk (fsync). Throws WriteError.
void syncFile(const std::string& path);

/// Flushes a folder's entries (fsync on the folder), so renames in it survive a power loss.
/// Best effort: errors are ignored (some file systems refuse it).
void syncDirectory(const std::string& directory);

/// Renames `from` to `to` atomically (both in one folder). Throws WriteError; removes `from` then.
void commitFile(const std::string& from, const std::string& to);

/// Removes a file if it exists; never throws.
void removeQuietly(const std::string& path) noexcept;

/// Writes `content` to `path` via its temporary: create, write, fsync when `durable`, rename.
/// On any failure the temporary is removed and WriteError thrown; `path` keeps its old content.
void writeFileAtomically(const std::string& path, const std::string& content, bool durable);

/// "<what> <path>: <strerror(error)>", for WriteError messages.
std::string describeError(const std::string& what, const std::string& path, int error);

} // namespace seastate::vis::detail
