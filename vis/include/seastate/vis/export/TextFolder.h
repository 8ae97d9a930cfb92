// A set of text files written into one folder with the export's file rules (docs/export.md,
// "Files SeaState touches"): nothing outside the folder is touched, no link is followed, no file
// is ever half-written, and a non-empty folder needs force. `seastate export-inputs` uses it.
#pragma once

#include <string>
#include <vector>

namespace seastate::vis {

/// One file of the set: a single path component and its whole content.
struct TextFile {
    std::string name;
    std::string content;
};

/// Checks `directory` for `names` without creating, writing or removing anything: throws
/// NotAFolder (a file, a dangling link), DirectoryNotEmpty (it holds anything and force is off),
/// ForeignFile (an entry with one of the names is not a regular file: never replaced), or
/// std::invalid_argument for a name that is not a plain file name.
void checkTextFolder(const std::string& directory, const std::vector<std::string>& names,
                     bool force);

/// Creates `directory` if missing and writes every file: first all under exclusive temporary
/// names (fsynced when `durable`), then renamed over their names, so a failure before the renames
/// leaves the folder as it was. Throws what checkTextFolder throws, and WriteError (the
/// temporaries are removed then).
void writeTextFolder(const std::string& directory, const std::vector<TextFile>& files, bool force,
                     bool durable = true);

} // namespace seastate::vis
