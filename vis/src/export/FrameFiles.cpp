// A parallel run's share of the frame files, written like ExportWriter writes them.
#include "datasets/ComponentPoints.h"
#include "datasets/SurfacePieces.h"
#include "export/OutputFolder.h"
#include "export/PolyDataFile.h"

#include <seastate/vis/export/FrameFiles.h>

#include <optional>
#include <stdexcept>
#include <string>

namespace seastate::vis {

struct FrameFilesWriter::Impl {
    Impl(const ExportOptions& o, int pieceNumber)
        : folder(o.directory), surfaceFile(o.compression, o.compressionLevel),
          componentFile(o.compression, o.compressionLevel), durable(o.durable),
          pieceIndex(pieceNumber) {
        if (o.surfacePieces > 0) {
            piece.emplace(pieceNumber, o.surfacePieces); // throws for a piece out of range
            if (pieceNumber == 0) {
                throw std::invalid_argument(
                    "FrameFilesWriter: piece 0 is the ExportWriter's (expected a piece in [1, " +
                    std::to_string(o.surfacePieces) + "))");
            }
        }
    }
    detail::OutputFolder folder;
    detail::PolyDataFile surfaceFile;
    detail::PolyDataFile componentFile;
    detail::ComponentPoints componentPoints;
    bool durable;
    int pieceIndex;
    std::optional<detail::SurfacePiece> piece; // only the surface piece, when set
};

FrameFilesWriter::FrameFilesWriter(const ExportOptions& options, int piece)
    : m_impl(std::make_unique<Impl>(options, piece)) {}

FrameFilesWriter::~FrameFilesWriter() = default;

void FrameFilesWriter::write(std::size_t index, const FrameInfo& info,
                             const SurfacePolyData& surface,
                             const std::vector<ComponentRow>& components) {
    Impl& d = *m_impl;
    if (d.piece) {
        d.surfaceFile.write(d.piece->extract(surface), d.folder,
                            surfacePieceName(index, d.pieceIndex), false);
        return;
    }
    const std::string surfaceName = frameFileName("surface", index);
    d.surfaceFile.write(surface.polyData(), d.folder, surfaceName, false);
    try {
        d.componentPoints.update(info.time, components);
        d.componentFile.write(d.componentPoints.polyData(), d.folder,
                              frameFileName("components", index), false);
    } catch (...) {
        d.folder.removeQuietly(surfaceName);
        throw;
    }
}

void FrameFilesWriter::sync(std::size_t index) const {
    const Impl& d = *m_impl;
    if (!d.durable) {
        return;
    }
    if (d.piece) {
        d.folder.sync(surfacePieceName(index, d.pieceIndex));
        return;
    }
    d.folder.sync(frameFileName("surface", index));
    d.folder.sync(frameFileName("components", index));
}

void FrameFilesWriter::discard(std::size_t index) const noexcept {
    try {
        if (m_impl->piece) {
            m_impl->folder.removeQuietly(surfacePieceName(index, m_impl->pieceIndex));
            return;
        }
        m_impl->folder.removeQuietly(frameFileName("surface", index));
        m_impl->folder.removeQuietly(frameFileName("components", index));
    } catch (...) { // NOLINT(bugprone-empty-catch): a name that cannot be built names no file
    }
}

} // namespace seastate::vis
