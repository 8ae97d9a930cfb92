// The vertical section: a vtkStructuredGrid sheet with Speed and DynamicPressure, arrows from
// vtkGlyph3D, in a renderer layer of its own that shares the sea's camera.
#include <seastate/vis/scene/Colormaps.h>
#include <seastate/vis/scene/SectionView.h>

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkDataSetMapper.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStructuredGrid.h>

#include <algorithm>
#include <cmath>

namespace seastate::vis {

struct SectionView::Impl {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkStructuredGrid> grid;
    vtkNew<vtkFloatArray> velocity, speed, pressure;
    vtkNew<vtkLookupTable> table;
    vtkNew<vtkDataSetMapper> sheetMapper;
    vtkNew<vtkActor> sheet;
    vtkNew<vtkPolyData> arrowPoints; ///< every other point of the sheet, with its velocity
    vtkNew<vtkFloatArray> arrowVectors;
    vtkNew<vtkArrowSource> arrow;
    vtkNew<vtkGlyph3D> glyphs;
    vtkNew<vtkPolyDataMapper> glyphMapper;
    vtkNew<vtkActor> glyphActor;
    double lo = 0.0, hi = 1.0;
    double maxSpeed = 0.0, maxPressure = 0.0;
    bool visible = false;
};

namespace {

void fillTable(vtkLookupTable* table, Colormap colormap, double lo, double hi) {
    constexpr int kColours = 256;
    table->SetNumberOfTableValues(kColours);
    for (int i = 0; i < kColours; ++i) {
        const Rgb c = colormapColor(colormap, static_cast<double>(i) / (kColours - 1));
        table->SetTableValue(i, c.r, c.g, c.b, 1.0);
    }
    table->SetTableRange(lo, hi);
}

} // namespace

SectionView::SectionView() : m_impl(std::make_unique<Impl>()) {
    Impl& d = *m_impl;
    d.velocity->SetName("Velocity");
    d.velocity->SetNumberOfComponents(3);
    d.speed->SetName("Speed");
    d.pressure->SetName("DynamicPressure");
    d.grid->GetPointData()->AddArray(d.velocity);
    d.grid->GetPointData()->AddArray(d.speed);
    d.grid->GetPointData()->AddArray(d.pressure);
    d.grid->GetPointData()->SetActiveVectors("Velocity");
    d.sheetMapper->SetInputData(d.grid);
    d.sheetMapper->SetLookupTable(d.table);
    d.sheetMapper->SetScalarModeToUsePointFieldData();
    d.sheetMapper->SelectColorArray("Speed");
    d.sheetMapper->UseLookupTableScalarRangeOn();
    // The arrows lie in the sheet's plane: push the sheet back in depth so they stay in front.
    d.sheetMapper->SetResolveCoincidentTopologyToPolygonOffset();
    d.sheetMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(4.0, 8.0);
    d.sheet->SetMapper(d.sheetMapper);
    d.sheet->GetProperty()->SetAmbient(0.6);
    d.sheet->GetProperty()->SetDiffuse(0.4);
    d.arrow->SetTipResolution(8);
    d.arrow->SetTipRadius(0.2);
    d.arrow->SetShaftRadius(0.06);
    d.arrow->SetShaftResolution(8);
    d.arrowVectors->SetName("Velocity");
    d.arrowVectors->SetNumberOfComponents(3);
    d.arrowPoints->GetPointData()->SetVectors(d.arrowVectors);
    d.glyphs->SetInputData(d.arrowPoints);
    d.glyphs->SetSourceConnection(d.arrow->GetOutputPort());
    d.glyphs->SetVectorModeToUseVector();
    d.glyphs->SetScaleModeToScaleByVector();
    d.glyphs->OrientOn();
    d.glyphMapper->SetInputConnection(d.glyphs->GetOutputPort());
    d.glyphMapper->ScalarVisibilityOff();
    d.glyphActor->SetMapper(d.glyphMapper);
    d.glyphActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    d.glyphActor->GetProperty()->SetAmbient(0.5);
    d.renderer->AddActor(d.sheet);
    d.renderer->AddActor(d.glyphActor);
    d.renderer->SetLayer(1);
    d.renderer->InteractiveOff(); // clicks and the camera stay the sea renderer's
    d.renderer->DrawOff();
    setField(SectionField::Speed);
}

SectionView::~SectionView() = default;

void SectionView::attach(vtkRenderWindow* window, vtkRenderer* sea) {
    Impl& d = *m_impl;
    window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 2));
    d.renderer->SetActiveCamera(sea->GetActiveCamera());
    window->AddRenderer(d.renderer);
}

void SectionView::setVisible(bool visible) {
    m_impl->visible = visible;
    m_impl->renderer->SetDraw(visible ? 1 : 0);
}

bool SectionView::visible() const {
    return m_impl->visible;
}

void SectionView::setField(SectionField field) {
    Impl& d = *m_impl;
    m_field = field;
    if (field == SectionField::Speed) {
        d.lo = 0.0;
        d.hi = d.maxSpeed > 0.0 ? d.maxSpeed : 1.0;
        d.sheetMapper->SelectColorArray("Speed");
        fillTable(d.table, Colormap::Viridis, d.lo, d.hi);
        d.glyphActor->GetProperty()->SetColor(1.0, 1.0, 1.0); // on viridis' dark blues
    } else {
        d.hi = d.maxPressure > 0.0 ? d.maxPressure : 1.0;
        d.lo = -d.hi;
        d.sheetMapper->SelectColorArray("DynamicPressure");
        fillTable(d.table, Colormap::Balance, d.lo, d.hi);
        d.glyphActor->GetProperty()->SetColor(0.1, 0.1, 0.1); // on the white about p = 0
    }
    d.sheetMapper->Modified();
}

void SectionView::update(const core::VolumeFrame& frame) {
    Impl& d = *m_impl;
    const auto n = static_cast<vtkIdType>(frame.pressure.size());
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(n);
    d.velocity->SetNumberOfTuples(n);
    d.speed->SetNumberOfTuples(n);
    d.pressure->SetNumberOfTuples(n);
    d.maxSpeed = 0.0;
    d.maxPressure = 0.0;
    for (vtkIdType i = 0; i < n; ++i) {
        const auto p = static_cast<std::size_t>(i) * 3;
        points->SetPoint(i, frame.positions[p], frame.positions[p + 1], frame.positions[p + 2]);
        const double* v = &frame.velocity[p];
        d.velocity->SetTuple3(i, v[0], v[1], v[2]);
        const double s = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        d.speed->SetValue(i, static_cast<float>(s));
        d.pressure->SetValue(i, static_cast<float>(frame.pressure[static_cast<std::size_t>(i)]));
        d.maxSpeed = std::max(d.maxSpeed, s);
        d.maxPressure =
            std::max(d.maxPressure, std::abs(frame.pressure[static_cast<std::size_t>(i)]));
    }
    d.grid->SetDimensions(frame.pointsX, frame.pointsY, frame.pointsZ);
    d.grid->SetPoints(points);
    d.velocity->Modified();
    d.speed->Modified();
    d.pressure->Modified();
    // Arrows at every third point each way, three cells long at s95.
    vtkNew<vtkPoints> arrowPoints;
    d.arrowVectors->SetNumberOfTuples(0);
    for (int k = 0; k < frame.pointsZ; k += 3) {
        for (int j = 0; j < frame.pointsY; j += 3) {
            for (int i = 0; i < frame.pointsX; i += 3) {
                const vtkIdType p = i + static_cast<vtkIdType>(frame.pointsX) *
                                            (j + static_cast<vtkIdType>(frame.pointsY) * k);
                arrowPoints->InsertNextPoint(points->GetPoint(p));
                d.arrowVectors->InsertNextTuple(d.velocity->GetTuple3(p));
            }
        }
    }
    d.arrowPoints->SetPoints(arrowPoints);
    d.arrowVectors->Modified();
    d.arrowPoints->Modified();
    double spacing = 1.0;
    if (n >= 2) {
        const double dx = frame.positions[3] - frame.positions[0];
        const double dz = frame.positions[5] - frame.positions[2];
        spacing = std::max(std::hypot(dx, dz), 1e-6);
    }
    d.glyphs->SetScaleFactor(d.maxSpeed > 0.0 ? 3.0 * spacing / d.maxSpeed : 0.0);
    d.grid->Modified();
    setField(m_field);
}

void SectionView::currentRange(double& lo, double& hi) const {
    lo = m_impl->lo;
    hi = m_impl->hi;
}

vtkRenderer* SectionView::renderer() const {
    return m_impl->renderer;
}

vtkActor* SectionView::sheetActor() const {
    return m_impl->sheet;
}

vtkActor* SectionView::glyphActor() const {
    return m_impl->glyphActor;
}

} // namespace seastate::vis
