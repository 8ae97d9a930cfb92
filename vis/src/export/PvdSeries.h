// The ParaView collection (.pvd) index of a time series, grown in place after every frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace seastate::vis::detail {

class OutputFolder;

/// <VTKFile type="Collection"> with one <DataSet timestep="t" part="0" file="..."/> line per
/// frame. The first write() creates the file whole (a temporary renamed over whatever had the
/// name) and keeps it open; later ones write only the new lines and the fixed closing tail
/// ("  </Collection>\n</VTKFile>\n") over the old tail, in one write whose blocks were reserved
/// first, so a frame costs the same however long the series is, and a crash or a failed write
/// leaves the old index or the new one, never a part.
class PvdSeries {
public:
    /// The index `name` in `folder` (which must outlive it); nothing is written yet.
    PvdSeries(const OutputFolder& folder, std::string name);
    ~PvdSeries();
    PvdSeries(const PvdSeries&) = delete;
    PvdSeries& operator=(const PvdSeries&) = delete;
    /// Adds a frame in memory: time (s) and the data file's path relative to the .pvd.
    void add(double time, const std::string& file);
    /// Drops the last added frame (when writing it failed), written or not.
    void removeLast();
    std::size_t size() const { return m_written.size() + m_pending.size(); }
    /// Writes what was added or removed since the last write. Throws WriteError; the file then
    /// lists what it listed before.
    void write(bool durable);
    const std::string& name() const { return m_name; }

private:
    /// After a write that stopped short: puts the old tail back (best effort).
    void restoreTail() noexcept;

    const OutputFolder& m_folder;
    std::string m_name;
    int m_fd = -1;                        ///< the index file, from the first write on
    std::vector<std::uint64_t> m_written; ///< offset of each listed frame's line in the file
    std::vector<std::string> m_pending;   ///< lines added since the last write
    std::uint64_t m_listedEnd = 0;        ///< where the tail goes: after the last listed line
    std::uint64_t m_fileSize = 0;         ///< the file's size on disk
};

} // namespace seastate::vis::detail
