// The tiles of a surface for a space-parallel export: piece p of n holds the triangles of one
// band of rows (by rest z), with the vertices they use, so neighbouring pieces share their edge
// vertices and join without cracks; and the .pvtp file that lists the pieces.
#pragma once

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkIdList;

namespace seastate::vis {
class SurfacePolyData;
}

namespace seastate::vis::detail {

/// Piece `piece` of `pieces` of a surface: the triangles are ordered by the rest z of their
/// centroid (then by index) and cut into `pieces` runs of equal count, so the pieces are bands of
/// rows of the grid. The topology is rebuilt only when the surface's mesh changes; every frame
/// copies the points, point arrays and field data of the piece's vertices, bit for bit.
class SurfacePiece {
public:
    /// Throws std::invalid_argument unless 0 <= piece < pieces.
    SurfacePiece(int piece, int pieces);
    /// The piece of `surface` as it is now (owned by this object).
    vtkPolyData* extract(const SurfacePolyData& surface);

private:
    void rebuild(const SurfacePolyData& surface);

    int m_piece;
    int m_pieces;
    vtkNew<vtkPolyData> m_polyData;
    vtkNew<vtkIdList> m_vertices; ///< the surface's vertex of each piece vertex
    std::size_t m_meshVertices = 0;
    vtkMTimeType m_meshTime = 0;
};

/// The .pvtp text (VTK's PPolyData format, as vtkXMLPPolyDataWriter writes it) naming the
/// `pieces` files pieceName(i) whose arrays are those of `piece` (any one of them).
std::string pvtpText(vtkPolyData* piece, int pieces, const std::vector<std::string>& pieceNames);

} // namespace seastate::vis::detail
