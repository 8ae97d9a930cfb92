// A CSV table that grows frame by frame under a temporary name and is renamed when the run ends.
#pragma once

#include <cstdint>
#include <string>

namespace seastate::vis::detail {

class OutputFolder;

/// Appends whole chunks (one frame's rows) to a temporary in the folder; a failed append is cut
/// back to the last complete chunk, so the table always ends with a complete frame. close() syncs
/// and renames it to `name`.
class CsvAppender {
public:
    /// Creates the temporary (OutputFolder::createTemporary) and writes the header line. Throws
    /// WriteError. `folder` must outlive the table.
    CsvAppender(const OutputFolder& folder, std::string name, const std::string& header);
    ~CsvAppender();
    CsvAppender(const CsvAppender&) = delete;
    CsvAppender& operator=(const CsvAppender&) = delete;

    /// Appends `chunk`. Throws WriteError after truncating the file back to its previous size.
    void append(const std::string& chunk);
    /// Cuts the table back to `size` bytes (a size it had before); best effort, never throws.
    void truncate(std::uint64_t size) noexcept;
    /// Syncs (when `durable`), closes and renames the temporary to the final path. Throws
    /// WriteError (the temporary is removed then). Does nothing the second time.
    void close(bool durable);
    /// Bytes of complete content.
    std::uint64_t size() const { return m_size; }

private:
    const OutputFolder& m_folder;
    std::string m_name;
    std::string m_temporary;
    int m_fd = -1;
    std::uint64_t m_size = 0;
};

} // namespace seastate::vis::detail
