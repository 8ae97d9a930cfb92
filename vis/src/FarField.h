// The far field of the sea surface: a fog that blends the surface into the sky behind it toward
// the grid's edge, so the grid ends in haze rather than in a jagged edge against the sky.
#pragma once

class vtkActor;

namespace seastate::vis {

/// Where the fog lies and what it blends to. Distances are horizontal from the centre (m).
struct FogParams {
    double centreX = 0.0;
    double centreZ = 0.0;
    double start = 1.0e30; ///< no fog nearer than this (m)
    double end = 2.0e30;   ///< all sky from here on (m)
    /// The sky's gradient background: colour at the viewport's bottom and top rows, and the
    /// viewport's bottom row and height (window pixels).
    double skyBottom[3] = {0.0, 0.0, 0.0};
    double skyTop[3] = {0.0, 0.0, 0.0};
    double viewportY = 0.0;
    double viewportHeight = 1.0;
};

/// Adds the fog to the actor's shaders (its mapper must be set) (VTK's polydata shaders through
/// shader replacements): after lighting and colouring, the fragment's colour is mixed with the
/// sky's colour at its row by smoothstep(start, end, r), r its horizontal distance from the centre.
void installFog(vtkActor* actor);
/// Sets the fog's uniforms (cheap: no shader rebuild).
void setFog(vtkActor* actor, const FogParams& fog);

} // namespace seastate::vis
