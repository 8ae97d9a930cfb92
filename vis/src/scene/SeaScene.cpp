// The sea's renderer: surface colouring, scalar bar, sun and sky, camera following the viewpoint.
#include "scene/ScalarBar.h"
#include "scene/SceneMarkers.h"

#include <seastate/vis/scene/FarField.h>
#include <seastate/vis/scene/SeaScene.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCullerCollection.h>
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
#include <vtkShaderProperty.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seastate::vis {
namespace {

// The near clipping plane's share of the far plane's distance at least: small, so that a camera
// low over the sea sees the water under it; beforeRender moves it out when the camera is high.
constexpr double kNearTolerance = 1e-5;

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
      m_farSea(makeFarSea()), m_mapper(vtkSmartPointer<vtkPolyDataMapper>::New()),
      m_scalarBar(std::make_unique<detail::ScalarBar>()), m_sun(vtkSmartPointer<vtkLight>::New()),
      m_overlays(std::make_unique<ChartOverlays>()) {
    m_renderer->SetLayer(0);
    // No FXAA: it would smooth the stair steps of the crests' silhouettes at grazing angles, but
    // costs a third more render time on a software rasteriser (docs/gui.md, Performance).
    // The sky and the far sea are drawn by m_farSea (FarField.h); the background is only seen
    // if it is not.
    const FogParams colours;
    m_renderer->SetBackground(colours.skyHorizon[0], colours.skyHorizon[1], colours.skyHorizon[2]);
    m_renderer->SetNearClippingPlaneTolerance(kNearTolerance);
    // The far sea has no bounds for the frustum culler to judge it by: nothing here is culled.
    m_renderer->GetCullers()->RemoveAllItems();
    m_renderer->AddActor(m_farSea);

    m_mapper->SetScalarModeToUsePointFieldData();
    m_mapper->ScalarVisibilityOn();
    m_mapper->SetColorModeToMapScalars();
    m_mapper->UseLookupTableScalarRangeOn();
    // Map each fragment's interpolated value, not each vertex's colour: a coarse far-field
    // triangle spanning several colours otherwise blends them in RGB across its face.
    m_mapper->InterpolateScalarsBeforeMappingOn();
    m_actor->SetMapper(m_mapper);
    vtkProperty* property = m_actor->GetProperty();
    property->SetInterpolationToPhong();
    property->SetAmbient(0.20);
    property->SetDiffuse(0.80);
    property->SetSpecular(0.45);
    property->SetSpecularPower(60.0);
    property->SetSpecularColor(1.0, 0.98, 0.92);
    // Both faces of the surface are lit with its own (upward) normals. VTK flips the normal of a
    // back face; the sea's triangles are counter-clockwise seen from above, so a back face is
    // either a folded crest (J <= 0, the foam colour of the folding map) or a face beyond a crest
    // that wins the depth test against the front face it meets at the crest's silhouette, and
    // with a flipped normal it faced away from both lights: a black pinhole.
    m_actor->GetShaderProperty()->AddFragmentShaderReplacement(
        "if (gl_FrontFacing == false) { normalVCVSOutput = -normalVCVSOutput; }", false, "", true);
    m_actor->VisibilityOff(); // until a surface arrives
    installFog(m_actor);
    m_renderer->AddActor(m_actor);

    // A low key light that moves with the camera, from ahead and to the left of it, so the wave
    // faces turned toward it and away from it differ (and its highlight glints on the faces
    // between it and the viewer) in every view and under every colormap, plus a dim headlight
    // that fills the faces turned away.
    m_renderer->AutomaticLightCreationOff();
    m_sun->SetLightTypeToCameraLight();
    m_sun->SetPositional(false);
    m_sun->SetPosition(-0.6, 0.75, -0.4); // camera coordinates: the camera at +z, up +y
    m_sun->SetFocalPoint(0.0, 0.0, 0.0);
    m_sun->SetColor(1.0, 0.97, 0.90);
    m_sun->SetIntensity(1.0);
    m_renderer->AddLight(m_sun);
    auto headlight = vtkSmartPointer<vtkLight>::New();
    headlight->SetLightTypeToHeadlight();
    headlight->SetIntensity(0.35);
    m_renderer->AddLight(headlight);

    m_scalarBar->addTo(m_renderer);

    m_markers = std::make_unique<SceneMarkers>(m_renderer);
    m_beforeRender = vtkSmartPointer<vtkCallbackCommand>::New();
    m_beforeRender->SetClientData(this);
    m_beforeRender->SetCallback([](vtkObject*, unsigned long, void* scene, void*) {
        static_cast<SeaScene*>(scene)->beforeRender();
    });
    m_renderer->AddObserver(vtkCommand::StartEvent, m_beforeRender);

    setColoring(m_coloring);
    resetCamera(0.0, 0.0, 120.0, 0.0);
}

SeaScene::~SeaScene() = default;

void SeaScene::attach(vtkRenderWindow* window) {
    window->AddRenderer(m_renderer); // the charts have a window of their own (attachCharts)
}

void SeaScene::setSurface(vtkPolyData* surface) {
    m_surface = surface;
    m_gridHalfSize = 0.0;
    if (surface != nullptr && surface->GetNumberOfPoints() > 0) {
        double bounds[6];
        surface->GetBounds(bounds);
        m_gridHalfSize = 0.5 * std::min(bounds[1] - bounds[0], bounds[5] - bounds[4]);
    }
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
    const bool shaded = options.field == ColorField::Shaded;
    m_mapper->SelectColorArray(fieldArrayName(options.field).c_str());
    m_mapper->SetScalarVisibility(!shaded);
    const Rgb sea = shadedSeaColor();
    m_actor->GetProperty()->SetColor(sea.r, sea.g, sea.b);
    m_scalarBar->setTitle(fieldTitle(options.field));
    m_scalarBar->setVisible(options.showScalarBar && !shaded);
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
    // Looking downwind from behind and above, 30 degrees below the horizon.
    const double elevation = 30.0 * 3.14159265358979323846 / 180.0;
    const double horizontal = distance * std::cos(elevation);
    const double position[3] = {viewX - horizontal * std::cos(windDirection),
                                distance * std::sin(elevation),
                                viewZ - horizontal * std::sin(windDirection)};
    const double focal[3] = {viewX, 0.0, viewZ};
    const double up[3] = {0.0, 1.0, 0.0};
    setCamera(position, focal, up, viewX, viewZ, 40.0);
}

void SeaScene::setCamera(const double position[3], const double focal[3], const double viewUp[3],
                         double viewX, double viewZ, double viewAngleDeg) {
    m_viewX = viewX;
    m_viewZ = viewZ;
    vtkCamera* camera = m_renderer->GetActiveCamera();
    camera->SetFocalPoint(focal[0], focal[1], focal[2]);
    camera->SetPosition(position[0], position[1], position[2]);
    camera->SetViewUp(viewUp[0], viewUp[1], viewUp[2]);
    camera->OrthogonalizeViewUp();
    camera->SetViewAngle(viewAngleDeg);
    m_renderer->ResetCameraClippingRange();
}

void SeaScene::setWind(double speed, double direction) {
    m_markers->setWind(speed, direction);
}

void SeaScene::setArrowLabel(const std::string& label) {
    m_markers->setArrowLabel(label);
}

std::string SeaScene::arrowLabel() const {
    return m_markers->arrowLabel();
}

bool SeaScene::windArrowOnScreen(double tail[2], double tip[2]) const {
    return m_markers->arrowOnScreen(tail, tip);
}

bool SeaScene::windArrow(double direction[3], double& length) const {
    m_markers->arrow(direction, length);
    return m_markers->arrowVisible();
}

double SeaScene::scaleBarLength() const {
    return m_markers->scaleLength();
}

void SeaScene::beforeRender() {
    m_markers->update(m_viewX, m_viewZ);
    vtkCamera* camera = m_renderer->GetActiveCamera();
    double eye[3];
    camera->GetPosition(eye);
    FogParams fog;
    fog.cameraX = eye[0];
    fog.cameraZ = eye[2];
    if (m_gridHalfSize > 0.0) {
        // Haze 0.95 at the grid's edge: there the far sea's colour and the surface's are one.
        fog.length = fogLength(m_gridHalfSize);
    }
    const std::array<double, 3> shown{fog.cameraX, fog.cameraZ, fog.length};
    if (shown != m_fogShown) {
        setFog(m_actor, fog);
        m_fogShown = shown;
    }
    const int* size = m_renderer->GetSize();
    const int* origin = m_renderer->GetOrigin();
    setFarSea(m_farSea, camera, fog, origin[0], origin[1], size[0], size[1]);
    // VTK puts the near plane at kNearTolerance of the far plane's distance when the scene's
    // box holds the camera's foot; nothing is nearer than the camera's height above the box's
    // top, so the near plane goes out to half of that and the depth buffer keeps its precision.
    double range[2];
    m_renderer->ResetCameraClippingRange();
    camera->GetClippingRange(range);
    double bounds[6];
    m_renderer->ComputeVisiblePropBounds(bounds);
    if (bounds[0] <= bounds[1] && eye[1] > bounds[3]) {
        const double nearest = 0.5 * (eye[1] - bounds[3]);
        if (nearest > range[0] && nearest < range[1]) {
            camera->SetClippingRange(nearest, range[1]);
        }
    }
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
