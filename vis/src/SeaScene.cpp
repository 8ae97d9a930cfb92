// The sea's renderer: surface colouring, scalar bar, sun and sky, camera following the viewpoint.
#include "ScalarBar.h"

#include <seastate/vis/SeaScene.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seastate::vis {
namespace {

// Fills (or creates) a float point array `name` of one component with f(i) for every point.
template <typename F>
void fillDerived(vtkPolyData* surface, const char* name, F f) {
    vtkPointData* pointData = surface->GetPointData();
    const vtkIdType n = surface->GetNumberOfPoints();
    auto* array = vtkFloatArray::SafeDownCast(pointData->GetArray(name));
    if (array == nullptr) {
        auto created = vtkSmartPointer<vtkFloatArray>::New();
        created->SetName(name);
        pointData->AddArray(created);
        array = created;
    }
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(n);
    float* out = array->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i) {
        out[i] = f(i);
    }
    array->Modified();
}

} // namespace

SeaScene::SeaScene()
    : m_renderer(vtkSmartPointer<vtkRenderer>::New()), m_actor(vtkSmartPointer<vtkActor>::New()),
      m_mapper(vtkSmartPointer<vtkPolyDataMapper>::New()),
      m_scalarBar(std::make_unique<detail::ScalarBar>()), m_sun(vtkSmartPointer<vtkLight>::New()),
      m_overlays(std::make_unique<ChartOverlays>()) {
    m_renderer->SetLayer(0);
    // A sky that is deeper blue overhead and hazy at the horizon.
    m_renderer->GradientBackgroundOn();
    m_renderer->SetBackground(0.84, 0.89, 0.94);
    m_renderer->SetBackground2(0.30, 0.52, 0.78);

    m_mapper->SetScalarModeToUsePointFieldData();
    m_mapper->ScalarVisibilityOn();
    m_mapper->SetColorModeToMapScalars();
    m_mapper->UseLookupTableScalarRangeOn();
    m_actor->SetMapper(m_mapper);
    vtkProperty* property = m_actor->GetProperty();
    property->SetInterpolationToPhong();
    property->SetAmbient(0.15);
    property->SetDiffuse(0.80);
    property->SetSpecular(0.35);
    property->SetSpecularPower(40.0);
    m_actor->VisibilityOff(); // until a surface arrives
    m_renderer->AddActor(m_actor);

    // A high sun behind the default camera plus the renderer's dim headlight for the shadows.
    m_renderer->AutomaticLightCreationOff();
    m_sun->SetLightTypeToSceneLight();
    m_sun->SetPositional(false);
    m_sun->SetPosition(-0.4, 1.0, -0.3);
    m_sun->SetFocalPoint(0.0, 0.0, 0.0);
    m_sun->SetColor(1.0, 0.97, 0.90);
    m_sun->SetIntensity(0.85);
    m_renderer->AddLight(m_sun);
    auto headlight = vtkSmartPointer<vtkLight>::New();
    headlight->SetLightTypeToHeadlight();
    headlight->SetIntensity(0.35);
    m_renderer->AddLight(headlight);

    m_scalarBar->addTo(m_renderer);

    setColoring(m_coloring);
    resetCamera(0.0, 0.0, 120.0, 0.0);
}

SeaScene::~SeaScene() = default;

void SeaScene::attach(vtkRenderWindow* window) {
    window->AddRenderer(m_renderer); // the charts have a window of their own (attachCharts)
}

void SeaScene::setSurface(vtkPolyData* surface) {
    m_surface = surface;
    m_mapper->SetInputData(surface);
    m_actor->SetVisibility(surface != nullptr);
    updateColoring();
}

void SeaScene::setColoring(const ColoringOptions& options) {
    if (!options.automaticRange &&
        (!std::isfinite(options.rangeMin) || !std::isfinite(options.rangeMax) ||
         !(options.rangeMin < options.rangeMax))) {
        throw std::invalid_argument("colour range must be finite with min < max (got [" +
                                    std::to_string(options.rangeMin) + ", " +
                                    std::to_string(options.rangeMax) + "])");
    }
    m_coloring = options;
    m_mapper->SelectColorArray(fieldArrayName(options.field).c_str());
    m_scalarBar->setTitle(fieldTitle(options.field));
    m_scalarBar->setVisible(options.showScalarBar);
    m_table = nullptr; // rebuilt for the new map
    updateColoring();
}

void SeaScene::currentRange(double& lo, double& hi) const {
    lo = m_rangeLo;
    hi = m_rangeHi;
}

void SeaScene::updateColoring() {
    double lo = m_coloring.rangeMin;
    double hi = m_coloring.rangeMax;
    if (m_surface != nullptr) {
        vtkPointData* pointData = m_surface->GetPointData();
        if (m_coloring.field == ColorField::Slope) {
            vtkDataArray* normals = pointData->GetArray("Normals");
            if (normals != nullptr && normals->GetNumberOfComponents() == 3) {
                fillDerived(m_surface, "Slope", [normals](vtkIdType i) {
                    double n[3];
                    normals->GetTuple(i, n);
                    // |grad y| = tan(tilt) = sqrt(nx^2 + nz^2) / ny for a unit upward normal.
                    const double ny = std::max(n[1], 1e-3);
                    return static_cast<float>(std::sqrt(n[0] * n[0] + n[2] * n[2]) / ny);
                });
            }
        } else if (m_coloring.field == ColorField::HorizontalDisplacement &&
                   pointData->GetArray("HorizontalDisplacement") == nullptr) {
            vtkDataArray* displacement = pointData->GetArray("Displacement");
            if (displacement != nullptr && displacement->GetNumberOfComponents() == 3) {
                fillDerived(m_surface, "HorizontalDisplacement", [displacement](vtkIdType i) {
                    double d[3];
                    displacement->GetTuple(i, d);
                    return static_cast<float>(std::hypot(d[0], d[2]));
                });
            }
        }
        vtkDataArray* scalars = pointData->GetArray(fieldArrayName(m_coloring.field).c_str());
        if (m_coloring.automaticRange && scalars != nullptr && scalars->GetNumberOfTuples() > 0) {
            double range[2];
            scalars->GetRange(range, 0);
            lo = range[0];
            hi = range[1];
            if (m_coloring.colormap == Colormap::Balance) {
                const double half = std::max(std::abs(lo), std::abs(hi));
                lo = -half;
                hi = half;
            }
        }
    }
    if (!(hi > lo)) {
        // A flat (calm) field: give the table a small range around the value.
        const double centre = std::isfinite(lo) ? lo : 0.0;
        lo = centre - 0.5;
        hi = centre + 0.5;
        if (m_coloring.field == ColorField::Jacobian) {
            lo = centre - 1.0;
        }
    }
    applyLookupTable(lo, hi);
}

void SeaScene::applyLookupTable(double lo, double hi) {
    // Rebuilding the table is cheap (1024 entries) but only needed when the range moves visibly.
    const double span = hi - lo;
    if (m_table != nullptr && std::abs(lo - m_rangeLo) < 0.01 * span &&
        std::abs(hi - m_rangeHi) < 0.01 * span) {
        return;
    }
    m_rangeLo = lo;
    m_rangeHi = hi;
    m_table = makeLookupTable(m_coloring.colormap, lo, hi);
    m_mapper->SetLookupTable(m_table);
    m_scalarBar->setTable(m_table, lo, hi);
}

void SeaScene::followViewpoint(double viewX, double viewZ) {
    const double dx = viewX - m_viewX;
    const double dz = viewZ - m_viewZ;
    m_viewX = viewX;
    m_viewZ = viewZ;
    if (dx == 0.0 && dz == 0.0) {
        return;
    }
    vtkCamera* camera = m_renderer->GetActiveCamera();
    double position[3];
    double focal[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    camera->SetPosition(position[0] + dx, position[1], position[2] + dz);
    camera->SetFocalPoint(focal[0] + dx, focal[1], focal[2] + dz);
    m_renderer->ResetCameraClippingRange();
}

void SeaScene::resetCamera(double viewX, double viewZ, double distance, double windDirection) {
    m_viewX = viewX;
    m_viewZ = viewZ;
    vtkCamera* camera = m_renderer->GetActiveCamera();
    // Looking downwind from behind and above, 14 degrees below the horizon: with the 40 degree
    // view angle the upper part of the view shows the sky over the far sea.
    const double elevation = 14.0 * 3.14159265358979323846 / 180.0;
    const double horizontal = distance * std::cos(elevation);
    camera->SetFocalPoint(viewX, 0.0, viewZ);
    camera->SetPosition(viewX - horizontal * std::cos(windDirection),
                        distance * std::sin(elevation),
                        viewZ - horizontal * std::sin(windDirection));
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(40.0);
    camera->SetClippingRange(0.5, 100.0 * distance);
}

vtkRenderer* SeaScene::renderer() const {
    return m_renderer;
}

vtkActor* SeaScene::surfaceActor() const {
    return m_actor;
}

vtkScalarBarActor* SeaScene::scalarBarActor() const {
    return m_scalarBar->bar();
}

} // namespace seastate::vis
