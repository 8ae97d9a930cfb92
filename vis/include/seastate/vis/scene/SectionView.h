// The GUI's vertical section under the surface: the water column under a line, coloured by speed
// or dynamic pressure, with velocity glyphs, drawn as a cutaway over the 3D view's sea.
#pragma once

#include <seastate/core/evaluation/KinematicsVolume.h>

#include <vtkSmartPointer.h>

#include <memory>

class vtkActor;
class vtkRenderWindow;
class vtkRenderer;

namespace seastate::vis {

/// What colours the section.
enum class SectionField {
    Speed,           ///< |velocity| (m/s), viridis from 0
    DynamicPressure, ///< p + rho g y (Pa), blue-white-red symmetric about 0
};

/// The section's renderer (a layer above the sea's, sharing its camera, so that the opaque
/// surface does not hide the water under it), its coloured sheet and its glyphs. Hidden until
/// setVisible(true). Not thread-safe: use from the rendering thread.
class SectionView {
public:
    SectionView();
    ~SectionView();
    SectionView(const SectionView&) = delete;
    SectionView& operator=(const SectionView&) = delete;

    /// Adds the section's layer to `window` above `sea` (the sea scene's renderer), whose camera
    /// it shares. Both must outlive the view's use of them.
    void attach(vtkRenderWindow* window, vtkRenderer* sea);
    void setVisible(bool visible);
    bool visible() const;
    void setField(SectionField field);
    SectionField field() const { return m_field; }

    /// Draws `frame` (a sampleSection or sampleVolume frame): the sheet of its points coloured by
    /// the field over [0, s95] or [-p95, p95] (the 95th percentiles of the frame's speed and
    /// |p|; faster points take the top colour), and an arrow along the velocity at every third
    /// point each way, three cells long at s95.
    void update(const core::VolumeFrame& frame);
    /// The colour range of the last update (field unit).
    void currentRange(double& lo, double& hi) const;

    vtkRenderer* renderer() const;
    vtkActor* sheetActor() const;
    vtkActor* glyphActor() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    SectionField m_field = SectionField::Speed;
};

} // namespace seastate::vis
