// The frame files written by the other processes of a parallel run: each writes its share of
// the frames into the folder whose series one process lists with ExportWriter (docs/export.md,
// "Parallel runs with MPI").
#pragma once

#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/export/ExportWriter.h>
#include <seastate/vis/export/FrameInfo.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace seastate::vis {

/// Writes frames' surface_NNNNNN.vtp and components_NNNNNN.vtp (the very bytes ExportWriter
/// writes) into an existing output folder, opened once, with ExportWriter's file rules: exclusive
/// temporaries, no link followed, fsync (when durable) before the rename. It creates no index or
/// table and removes nothing but its own frames' files.
class FrameFilesWriter {
public:
    /// Opens `options.directory`, which an ExportWriter has prepared. With
    /// options.surfacePieces > 0 it writes only piece `piece` (in [1, surfacePieces)) of each
    /// frame's surface, surface_NNNNNN_P.vtp. Throws WriteError when the folder cannot be
    /// opened, std::invalid_argument for a piece out of range.
    explicit FrameFilesWriter(const ExportOptions& options, int piece = 0);
    ~FrameFilesWriter();
    FrameFilesWriter(const FrameFilesWriter&) = delete;
    FrameFilesWriter& operator=(const FrameFilesWriter&) = delete;

    /// Writes frame `index`'s two files (or its surface piece), complete and renamed when it
    /// returns, but not yet synced: with durable output call sync() before anyone lists them.
    /// Throws WriteError (or std::bad_alloc); no file of the frame is left then.
    void write(std::size_t index, const FrameInfo& info, const SurfacePolyData& surface,
               const std::vector<ComponentRow>& components);
    /// fsyncs frame `index`'s files (nothing without durable output). Safe on another thread
    /// while write() writes a later frame. Throws WriteError.
    void sync(std::size_t index) const;
    /// Removes frame `index`'s files if they are regular files. Never throws.
    void discard(std::size_t index) const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace seastate::vis
