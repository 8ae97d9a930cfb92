// The export folder, opened once: every file SeaState writes is created, renamed, synced and
// removed relative to it (docs/export.md, "Files SeaState touches"), so nobody who can write to
// the folder can make SeaState follow a symlink, truncate an existing file or write elsewhere.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace seastate::vis::detail {

/// What a folder entry is, looked at without following a symlink.
enum class EntryKind {
    Missing,
    RegularFile,
    Other, ///< a symlink, folder, FIFO, socket or device
};

/// An open folder (a file descriptor with O_DIRECTORY). Names are single path components inside
/// it; nothing ever follows a symlink at a name, and new files are only ever created exclusively
/// (O_CREAT | O_EXCL | O_NOFOLLOW), so a planted symlink, hard link or file is never written to.
class OutputFolder {
public:
    /// Opens the folder at `path` (following the path the user gave, once). Throws WriteError
    /// when it cannot be opened; ENOTDIR when `path` is not a folder.
    explicit OutputFolder(std::string path);
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    const std::string& path() const { return m_path; }
    /// "<folder>/<name>" quoted for messages.
    std::string describe(const std::string& name) const;

    /// Creates a new, empty file for writing under a fresh temporary name that stands for `name`
    /// ("<name>.<6 random letters>.tmp"), exclusively and without following links. Returns the
    /// descriptor and sets `temporary`. Throws WriteError.
    int createTemporary(const std::string& name, std::string& temporary) const;
    /// Renames `from` to `to` inside the folder (atomically replacing what `to` names, which is
    /// never followed). Throws WriteError and removes `from` then.
    void rename(const std::string& from, const std::string& to) const;
    /// Writes `content` to `name` via a temporary: create, write, fsync when `durable`, rename.
    /// Throws WriteError; `name` then keeps its old content and the temporary is gone.
    void writeAtomically(const std::string& name, const std::string& content, bool durable) const;
    /// writeAtomically, keeping the file open: returns its descriptor (write-only; the caller
    /// closes it), for a file that then grows in place (PvdSeries).
    int writeAtomicallyKeepOpen(const std::string& name, const std::string& content,
                                bool durable) const;
    /// fsyncs the regular file `name` (opened without following a link, without blocking).
    /// Throws WriteError.
    void sync(const std::string& name) const;
    /// fsyncs the folder itself, so renames in it survive a power loss. Best effort.
    void syncEntries() const noexcept;
    /// Removes `name` if it is a regular file (never a folder, never what a link points to).
    /// Never throws.
    void removeQuietly(const std::string& name) const noexcept;
    /// Like removeQuietly, but throws WriteError when a regular file cannot be removed.
    void remove(const std::string& name) const;
    EntryKind kind(const std::string& name) const noexcept;
    /// Size of the regular file `name` (bytes); 0 if there is none.
    std::uint64_t size(const std::string& name) const noexcept;
    /// The names in the folder (without "." and ".."). Throws WriteError.
    std::vector<std::string> list() const;

private:
    std::string m_path;
    int m_fd = -1;
};

/// Whether the output folder `directory` exists; throws NotAFolder when the path names something
/// else (a file, a FIFO, a symbolic link to nothing, which create_directories would call "File
/// exists").
bool folderExists(const std::string& directory);
/// Creates the output folder (and its parents) when it is missing. Throws NotAFolder or WriteError.
void createFolder(const std::string& directory);
/// The files of an earlier SeaState run in `folder` (the regular files whose names `isOurs`
/// accepts), which force replaces. Throws DirectoryNotEmpty when the folder holds anything and
/// force is off, ForeignFile when an entry with one of our names is not a regular file (SeaState
/// never removes or follows one).
std::vector<std::string> earlierFiles(const OutputFolder& folder, bool force,
                                      const std::function<bool(const std::string&)>& isOurs);

/// "<what> <quoted path>: <strerror(error)>", for WriteError messages.
std::string describeError(const std::string& what, const std::string& quotedPath, int error);

/// Writes all of `data` to `fd` (retrying on EINTR and short writes). Returns 0 or the errno.
int writeAll(int fd, const char* data, std::size_t size) noexcept;
/// Writes all of `data` to `fd` at `offset` (pwrite, retrying likewise). Returns 0 or the errno.
int writeAllAt(int fd, const char* data, std::size_t size, std::uint64_t offset) noexcept;

} // namespace seastate::vis::detail
