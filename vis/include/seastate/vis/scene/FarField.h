// The far field of the sea: aerial perspective (a fog by distance from the camera that turns the
// surface into the haze of the far sea) and the far sea itself, mean sea level drawn behind the
// surface out to the horizon, with the sky above the horizon, by one full-window quad whose
// fragments cast their view ray against the plane y = 0. So below the horizon there is water from
// every camera, the grid's edge lies in the haze, and the sky's gradient follows elevation, not
// the window's rows.
#pragma once

#include <vtkSmartPointer.h>

class vtkActor;
class vtkCamera;

namespace seastate::vis {

/// The fog and the far sea's colours. Distances are horizontal, from the camera (m).
struct FogParams {
    double cameraX = 0.0;
    double cameraZ = 0.0;
    /// Fog length L (m): fog(d) = 1 - exp(-(d / L)^4), the share of haze at distance d: clear
    /// near the camera (2 % at L / 2.6), all haze soon after L.
    double length = 1.0e30;
    double haze[3] = {0.60, 0.67, 0.73};       ///< the far sea at the horizon (greyer than the sky)
    double seaFar[3] = {0.10, 0.25, 0.36};     ///< mean sea level before the haze
    double skyHorizon[3] = {0.84, 0.89, 0.94}; ///< the sky just above the horizon
    double skyZenith[3] = {0.30, 0.52, 0.78};  ///< the sky overhead
};

/// The fog length (m) that turns the surface to haze (fog 0.95) at `reach` (m): reach / 3^(1/4).
double fogLength(double reach);
/// fog(d) = 1 - exp(-(d / length)^4) for a horizontal distance d (m).
double fogAt(double distance, double length);

/// Adds the fog to the surface actor's shaders (its mapper must be set): after lighting and
/// colouring, the fragment's colour is mixed with the haze by fog(d), d its horizontal distance
/// from the camera.
void installFog(vtkActor* actor);
/// Sets the fog's uniforms (cheap: no shader rebuild).
void setFog(vtkActor* actor, const FogParams& fog);

/// The far sea and sky: an actor to add to the sea's renderer before the surface. It is drawn at
/// the far end of the depth range, so everything else covers it; it has no bounds (the camera's
/// clipping range ignores it) and cannot be picked.
vtkSmartPointer<vtkActor> makeFarSea();
/// Sets the far sea's uniforms for `camera` and a viewport of `width` x `height` pixels whose
/// lower left corner is the window pixel (x0, y0).
void setFarSea(vtkActor* farSea, vtkCamera* camera, const FogParams& fog, double x0, double y0,
               double width, double height);

} // namespace seastate::vis
