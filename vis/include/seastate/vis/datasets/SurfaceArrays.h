// The point arrays a surface data set can carry, and parsing of the --arrays list that selects
// them.
#pragma once

#include <string>
#include <vector>

namespace seastate::vis {

/// Point arrays of the surface poly data (names as written to VTK files; see docs/export.md).
enum SurfaceArray : unsigned {
    kArrayDisplacement = 1U << 0U, ///< "Displacement", vec3 (m): position minus rest position
    kArrayHeight = 1U << 1U,       ///< "Height" (m): vertical displacement y
    kArrayHorizontalDisplacement = 1U << 2U, ///< "HorizontalDisplacement" (m): |(dx, dz)|
    kArrayJacobian = 1U << 3U,     ///< "Jacobian" (1): J of the horizontal map; <= 0 folds
    kArrayNormals = 1U << 4U,      ///< "Normals", unit vec3: surface normal
    kArrayRestPosition = 1U << 5U, ///< "RestPosition", vec3 (m): (x0, 0, z0)
    kAllSurfaceArrays = (1U << 6U) - 1U,
};

/// The name of a single array flag as written to files. Throws std::invalid_argument otherwise.
std::string surfaceArrayName(SurfaceArray array);

/// Names of the arrays in `arrays`, in the order above.
std::vector<std::string> surfaceArrayNames(unsigned arrays);

/// Parses a comma-separated list of array names ("Height,Normals"; case-insensitive; "all" for
/// every array; "none" for none). Throws std::invalid_argument naming an unknown entry.
unsigned parseSurfaceArrays(const std::string& list);

/// The core::SurfaceField flags an evaluator must compute to fill `arrays` (displacement always,
/// since the points need it).
unsigned evaluatorFieldsFor(unsigned arrays);

} // namespace seastate::vis
