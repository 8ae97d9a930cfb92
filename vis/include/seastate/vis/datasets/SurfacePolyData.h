// The sea surface as a vtkPolyData: the view grid's triangles with points at rest position plus
// displacement, and the point arrays and field data of docs/export.md. Arrays are allocated once
// per grid and updated in place each frame.
#pragma once

#include <seastate/core/evaluation/SurfaceEvaluator.h>
#include <seastate/core/grid/ViewGrid.h>
#include <seastate/vis/datasets/SurfaceArrays.h>
#include <seastate/vis/export/FrameInfo.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

class vtkPolyData;

namespace seastate::vis {

/// Owns the evaluator's output buffers and a vtkPolyData built from them.
/// Use: setGrid() when the grid changes, evaluate into output(), then update().
class SurfacePolyData {
public:
    /// `arrays` selects the point arrays (SurfaceArray flags); unknown bits throw
    /// std::invalid_argument.
    explicit SurfacePolyData(unsigned arrays = kAllSurfaceArrays);
    ~SurfacePolyData();
    SurfacePolyData(const SurfacePolyData&) = delete;
    SurfacePolyData& operator=(const SurfacePolyData&) = delete;

    /// Takes the rest positions and triangles of a view grid. Reallocates only when the vertex
    /// or triangle count changes; the topology is rebuilt only when the triangles differ.
    void setGrid(const core::ViewGrid& grid);
    /// The same from plain arrays: rest positions (m) and counter-clockwise triangles (three vertex
    /// indices each). Throws std::invalid_argument when sizes disagree or an index is out of range.
    void setMesh(const std::vector<double>& restX, const std::vector<double>& restZ,
                 const std::vector<std::uint32_t>& triangles);

    /// Buffers for SurfaceEvaluator::evaluateGrid, one value per vertex; the fields not needed by
    /// the selected arrays are null. Valid until the next setGrid/setMesh.
    const core::SurfaceOutput& output() const { return m_output; }
    /// The core::SurfaceField flags to evaluate.
    unsigned evaluatorFields() const;
    unsigned arrays() const { return m_arrays; }

    /// Moves the points to rest + displacement, refreshes the derived arrays and the field data
    /// from `info`, and marks the poly data modified.
    void update(const FrameInfo& info);

    std::size_t vertexCount() const { return m_vertexCount; }
    /// Rest positions (x, 0, z) of the vertices (m), three floats each, vertexCount() of them.
    const float* restPositions() const;
    /// The poly data (owned by this object; do not delete). Its arrays change on update().
    vtkPolyData* polyData() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    unsigned m_arrays;
    std::size_t m_vertexCount = 0;
    std::vector<float> m_dx, m_dy, m_dz, m_nx, m_ny, m_nz, m_jacobian;
    core::SurfaceOutput m_output;
};

} // namespace seastate::vis
