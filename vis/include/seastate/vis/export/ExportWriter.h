// The ParaView export of a run: a folder with surface.pvd + one .vtp per frame, components.pvd +
// one .vtp per frame, spectrum.csv and components.csv (docs/export.md describes every file).
#pragma once

#include <seastate/vis/datasets/SurfacePolyData.h>
#include <seastate/vis/export/Compression.h>
#include <seastate/vis/export/FrameInfo.h>
#include <seastate/vis/export/WriteError.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace seastate::vis {

/// What and how to export.
struct ExportOptions {
    std::string directory;                      ///< output folder; created when missing
    Compression compression = Compression::Lz4; /// of the .vtp data blocks
    int compressionLevel = 1;                   ///< 1 (fastest) to 9 (smallest), for zlib and lz4
    bool force = false;  ///< accept a non-empty folder; SeaState's series files in it are replaced
    bool durable = true; ///< fsync each file before renaming it (survives a power loss)
    /// 0: one surface_NNNNNN.vtp per frame. n >= 1: the surface of a frame is
    /// surface_NNNNNN.pvtp naming n row pieces surface_NNNNNN_P.vtp (a space-parallel run); an
    /// ExportWriter writes piece 0 and the .pvtp, FrameFilesWriter the other pieces.
    int surfacePieces = 0;
};

/// The folder exists and holds files, and ExportOptions::force is off.
class DirectoryNotEmpty : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// An entry of the output folder has a series file's name but is not a regular file (a symlink,
/// a folder, a FIFO): SeaState neither follows nor removes it, with or without force.
class ForeignFile : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// The output path names something that is not a folder (a file, say).
class NotAFolder : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// Wall-clock seconds spent per part of the export, summed over the frames written.
struct ExportTimings {
    double surface = 0.0;    ///< surface .vtp (VTK serialisation, compression, write, sync)
    double components = 0.0; ///< component .vtp
    double tables = 0.0;     ///< CSV rows
    double index = 0.0; ///< rewriting the two .pvd files (with durable output: syncing the frames
                        ///< and the index, on the syncer thread, overlapping the rest)
};

/// Writes the two .vtp files of frames; one per thread lets several threads write frames at once
/// (ExportWriter::writeFrameFiles). Reused between frames.
class FrameFileWriter {
public:
    FrameFileWriter(Compression compression, int compressionLevel);
    ~FrameFileWriter();
    FrameFileWriter(const FrameFileWriter&) = delete;
    FrameFileWriter& operator=(const FrameFileWriter&) = delete;

    /// Seconds this writer has spent on surface and component files (the other fields are 0).
    /// Read it from the thread that writes with it, or after that thread has ended.
    ExportTimings timings() const;

private:
    friend class ExportWriter;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Checks `options.directory` as ExportWriter's constructor does, without creating, writing or
/// removing anything (`seastate run --dry-run`): throws NotAFolder (a file, or a symbolic link to
/// nothing), DirectoryNotEmpty, ForeignFile, or WriteError when an existing folder cannot be
/// opened.
void checkExportFolder(const ExportOptions& options);

/// Writes frames in order. The folder is opened once and every file is created in it exclusively
/// under a fresh temporary name ("<name>.<6 random letters>.tmp"), never following a link, and
/// renamed when complete; the .pvd files are rewritten atomically after each frame, so at any
/// moment the folder is a valid series of the complete frames. With durable output the .pvd files
/// trail the frames on disk by at most two (writing blocks until the syncer catches up). The CSV
/// tables grow under their temporary names and are renamed by finish() (or the destructor), cut
/// back to the last complete frame after a write error.
class ExportWriter {
public:
    /// Prepares the folder and writes empty series. With force, an earlier run's files are removed
    /// only after the empty indexes have replaced its own, and only regular files with series
    /// names. Throws DirectoryNotEmpty (folder in use and no force), ForeignFile, NotAFolder,
    /// WriteError (cannot create or write the folder).
    explicit ExportWriter(const ExportOptions& options);
    /// Calls finish() if it was not called, ignoring errors.
    ~ExportWriter();
    ExportWriter(const ExportWriter&) = delete;
    ExportWriter& operator=(const ExportWriter&) = delete;

    /// Writes one frame: surface, components, table rows, then the updated .pvd files. Throws
    /// WriteError; the files of the failed frame are removed and the series stay as they were.
    void writeFrame(const FrameInfo& info, const SurfacePolyData& surface,
                    const std::vector<ComponentRow>& components,
                    const std::vector<SpectrumRow>& spectrum);
    /// writeFrame in two steps, for writing several frames at once. First step, safe on several
    /// threads at once for different frames, each thread with its own `worker`: writes frame
    /// `index`'s .vtp files (renamed, not yet listed). Throws WriteError; the files are removed
    /// then.
    void writeFrameFiles(FrameFileWriter& worker, std::size_t index, const FrameInfo& info,
                         const SurfacePolyData& surface,
                         const std::vector<ComponentRow>& components) const;
    /// Second step, in frame order from one thread at a time (index == nextFrameIndex()): appends
    /// the table rows and lists the frame. Throws WriteError; the frame's files are removed then.
    /// `synced`: the frame's files were fsynced by whoever wrote them (another process of a
    /// parallel run), so the syncer only lists them.
    void commitFrame(std::size_t index, const FrameInfo& info,
                     const std::vector<ComponentRow>& components,
                     const std::vector<SpectrumRow>& spectrum, bool synced = false);
    /// Removes the files of a frame written by writeFrameFiles that will not be committed.
    void discardFrameFiles(std::size_t index) const;
    /// The index the next committed frame gets.
    std::size_t nextFrameIndex() const;

    /// Closes and renames the tables. Throws WriteError. Later calls do nothing.
    void finish();

    /// Frames listed in the .pvd files so far (thread-safe).
    std::size_t frameCount() const;
    /// Bytes of the committed files (frames, tables, current .pvd files).
    std::uint64_t bytesWritten() const;
    const ExportTimings& timings() const;
    const std::string& directory() const;

private:
    void writeSurfacePieces(FrameFileWriter& worker, std::size_t index,
                            const SurfacePolyData& surface) const;

    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// The file name of frame `index` of a series, e.g. frameFileName("surface", 12) =
/// "surface_000012.vtp".
std::string frameFileName(const std::string& series, std::size_t index);
/// The surface file a series lists for frame `index`: frameFileName("surface", index), or
/// "surface_000012.pvtp" when the surface is written in `pieces` >= 1 pieces.
std::string surfaceFileName(std::size_t index, int pieces);
/// Piece `piece` of frame `index`'s surface: "surface_000012_1.vtp".
std::string surfacePieceName(std::size_t index, int piece);

} // namespace seastate::vis
