// Row bands of a surface and the parallel poly data file that lists them.
#include "datasets/SurfacePieces.h"

#include <seastate/vis/datasets/SurfacePolyData.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIndent.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace seastate::vis::detail {

SurfacePiece::SurfacePiece(int piece, int pieces) : m_piece(piece), m_pieces(pieces) {
    if (pieces < 1 || piece < 0 || piece >= pieces) {
        throw std::invalid_argument("SurfacePiece: expected 0 <= piece < pieces (got piece " +
                                    std::to_string(piece) + " of " + std::to_string(pieces) + ")");
    }
}

void SurfacePiece::rebuild(const SurfacePolyData& surface) {
    vtkPolyData* whole = surface.polyData();
    vtkCellArray* polys = whole->GetPolys();
    const vtkIdType triangles = polys->GetNumberOfCells();
    // By rest position, not by the displaced points: the pieces of a fixed grid stay the same.
    const float* rest = surface.restPositions();
    std::vector<double> key(static_cast<std::size_t>(triangles));
    std::vector<vtkIdType> ids(static_cast<std::size_t>(triangles) * 3);
    vtkNew<vtkIdList> cell;
    for (vtkIdType t = 0; t < triangles; ++t) {
        polys->GetCellAtId(t, cell);
        double z = 0.0;
        for (vtkIdType k = 0; k < 3; ++k) {
            const vtkIdType v = cell->GetId(k);
            ids[static_cast<std::size_t>(3 * t + k)] = v;
            z += static_cast<double>(rest[3 * v + 2]);
        }
        key[static_cast<std::size_t>(t)] = z;
    }
    std::vector<vtkIdType> order(static_cast<std::size_t>(triangles));
    std::iota(order.begin(), order.end(), vtkIdType{0});
    std::stable_sort(order.begin(), order.end(), [&](vtkIdType a, vtkIdType b) {
        return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)];
    });
    const vtkIdType begin = triangles * m_piece / m_pieces;
    const vtkIdType end = triangles * (m_piece + 1) / m_pieces;
    std::vector<vtkIdType> newIndex(surface.vertexCount(), -1);
    std::vector<vtkIdType> mine(order.begin() + begin, order.begin() + end);
    std::sort(mine.begin(), mine.end()); // the surface's own triangle order
    std::vector<vtkIdType> used;
    for (const vtkIdType t : mine) {
        for (vtkIdType k = 0; k < 3; ++k) {
            used.push_back(ids[static_cast<std::size_t>(3 * t + k)]);
        }
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    m_vertices->SetNumberOfIds(static_cast<vtkIdType>(used.size()));
    for (std::size_t i = 0; i < used.size(); ++i) {
        m_vertices->SetId(static_cast<vtkIdType>(i), used[i]);
        newIndex[static_cast<std::size_t>(used[i])] = static_cast<vtkIdType>(i);
    }
    vtkNew<vtkCellArray> pieceCells;
    pieceCells->AllocateExact(static_cast<vtkIdType>(mine.size()),
                              static_cast<vtkIdType>(mine.size()) * 3);
    for (const vtkIdType t : mine) {
        const vtkIdType triangle[3] = {
            newIndex[static_cast<std::size_t>(ids[static_cast<std::size_t>(3 * t)])],
            newIndex[static_cast<std::size_t>(ids[static_cast<std::size_t>(3 * t + 1)])],
            newIndex[static_cast<std::size_t>(ids[static_cast<std::size_t>(3 * t + 2)])]};
        pieceCells->InsertNextCell(3, triangle);
    }
    m_polyData->Initialize();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    m_polyData->SetPoints(points);
    m_polyData->SetPolys(pieceCells);
    vtkPointData* wholeData = whole->GetPointData();
    for (int a = 0; a < wholeData->GetNumberOfArrays(); ++a) {
        vtkDataArray* array = wholeData->GetArray(a);
        vtkSmartPointer<vtkDataArray> copy;
        copy.TakeReference(array->NewInstance());
        copy->SetName(array->GetName());
        copy->SetNumberOfComponents(array->GetNumberOfComponents());
        m_polyData->GetPointData()->AddArray(copy);
    }
    if (vtkDataArray* scalars = wholeData->GetScalars()) {
        m_polyData->GetPointData()->SetActiveScalars(scalars->GetName());
    }
    if (vtkDataArray* normals = wholeData->GetNormals()) {
        m_polyData->GetPointData()->SetActiveNormals(normals->GetName());
    }
    m_meshVertices = surface.vertexCount();
    m_meshTime = polys->GetMTime();
}

vtkPolyData* SurfacePiece::extract(const SurfacePolyData& surface) {
    vtkPolyData* whole = surface.polyData();
    if (surface.vertexCount() != m_meshVertices || whole->GetPolys()->GetMTime() != m_meshTime) {
        rebuild(surface);
    }
    m_polyData->GetPoints()->SetNumberOfPoints(m_vertices->GetNumberOfIds());
    whole->GetPoints()->GetData()->GetTuples(m_vertices, m_polyData->GetPoints()->GetData());
    m_polyData->GetPoints()->Modified();
    vtkPointData* wholeData = whole->GetPointData();
    vtkPointData* pieceData = m_polyData->GetPointData();
    for (int a = 0; a < wholeData->GetNumberOfArrays(); ++a) {
        vtkDataArray* to = pieceData->GetArray(a);
        to->SetNumberOfTuples(m_vertices->GetNumberOfIds());
        wholeData->GetArray(a)->GetTuples(m_vertices, to);
        to->Modified();
    }
    m_polyData->GetFieldData()->ShallowCopy(whole->GetFieldData());
    m_polyData->Modified();
    return m_polyData;
}

namespace {

vtkSmartPointer<vtkXMLDataElement> element(const char* name) {
    auto e = vtkSmartPointer<vtkXMLDataElement>::New();
    e->SetName(name);
    return e;
}

vtkSmartPointer<vtkXMLDataElement> dataArray(vtkDataArray* array, const char* name) {
    auto e = element("PDataArray");
    e->SetAttribute("type", array->GetDataType() == VTK_FLOAT    ? "Float32"
                            : array->GetDataType() == VTK_DOUBLE ? "Float64"
                                                                 : array->GetDataTypeAsString());
    e->SetAttribute("Name", name);
    e->SetIntAttribute("NumberOfComponents", array->GetNumberOfComponents());
    return e;
}

} // namespace

std::string pvtpText(vtkPolyData* piece, int pieces, const std::vector<std::string>& pieceNames) {
    auto root = element("VTKFile");
    root->SetAttribute("type", "PPolyData");
    root->SetAttribute("version", "1.0");
#ifdef VTK_WORDS_BIGENDIAN
    root->SetAttribute("byte_order", "BigEndian");
#else
    root->SetAttribute("byte_order", "LittleEndian");
#endif
    root->SetAttribute("header_type", "UInt32");
    auto parallel = element("PPolyData");
    parallel->SetIntAttribute("GhostLevel", 0);
    root->AddNestedElement(parallel);
    auto pointData = element("PPointData");
    vtkPointData* pd = piece->GetPointData();
    if (pd->GetScalars() != nullptr) {
        pointData->SetAttribute("Scalars", pd->GetScalars()->GetName());
    }
    if (pd->GetNormals() != nullptr) {
        pointData->SetAttribute("Normals", pd->GetNormals()->GetName());
    }
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
        pointData->AddNestedElement(dataArray(pd->GetArray(a), pd->GetArray(a)->GetName()));
    }
    parallel->AddNestedElement(pointData);
    auto points = element("PPoints");
    points->AddNestedElement(dataArray(piece->GetPoints()->GetData(), "Points"));
    parallel->AddNestedElement(points);
    for (int i = 0; i < pieces; ++i) {
        auto source = element("Piece");
        source->SetAttribute("Source", pieceNames[static_cast<std::size_t>(i)].c_str());
        parallel->AddNestedElement(source);
    }
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n";
    vtkIndent indent;
    vtkXMLUtilities::FlattenElement(root, out, &indent, 0);
    return out.str();
}

} // namespace seastate::vis::detail
