// The fog of the sea's far field and the far sea behind the surface, as shader replacements of
// VTK's polydata mapper.
#include <seastate/core/common/Angles.h>
#include <seastate/vis/scene/FarField.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

#include <algorithm>
#include <cmath>

namespace seastate::vis {
namespace {

using core::kPi;

void setColour(vtkUniforms* uniforms, const char* name, const double colour[3]) {
    uniforms->SetUniform3f(name, colour);
}

void setFogUniforms(vtkUniforms* uniforms, const FogParams& fog) {
    const float centre[2] = {static_cast<float>(fog.cameraX), static_cast<float>(fog.cameraZ)};
    uniforms->SetUniform2f("fogCentre", centre);
    uniforms->SetUniformf("fogLength", static_cast<float>(std::max(fog.length, 1e-6)));
    setColour(uniforms, "haze", fog.haze);
}

} // namespace

double fogLength(double reach) {
    return reach / std::pow(3.0, 0.25); // 1 - exp(-3) = 0.95
}

double fogAt(double distance, double length) {
    const double q = distance / length;
    return 1.0 - std::exp(-(q * q) * (q * q));
}

void installFog(vtkActor* actor) {
    // The model coordinates are the world's: the surface actor has no transform, and its points
    // go to the GPU as they are (floats already) rather than shifted and scaled.
    if (auto* mapper = vtkOpenGLPolyDataMapper::SafeDownCast(actor->GetMapper())) {
        mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
    }
    vtkShaderProperty* shaders = actor->GetShaderProperty();
    shaders->AddVertexShaderReplacement("//VTK::PositionVC::Dec", true,
                                        "//VTK::PositionVC::Dec\n"
                                        "out vec2 seaPlaneMC;\n",
                                        false);
    shaders->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true,
                                        "//VTK::PositionVC::Impl\n"
                                        "  seaPlaneMC = vertexMC.xz;\n",
                                        false);
    shaders->AddFragmentShaderReplacement("//VTK::PositionVC::Dec", true,
                                          "//VTK::PositionVC::Dec\n"
                                          "in vec2 seaPlaneMC;\n",
                                          false);
    // After the colour (TCoord::Impl applies a colour texture in some paths), before output.
    shaders->AddFragmentShaderReplacement(
        "//VTK::TCoord::Impl", true,
        "//VTK::TCoord::Impl\n"
        "  {\n"
        "    float q = distance(seaPlaneMC, fogCentre) / fogLength;\n"
        "    gl_FragData[0].rgb = mix(gl_FragData[0].rgb, haze, 1.0 - exp(-(q * q) * (q * q)));\n"
        "  }\n",
        false);
    setFog(actor, FogParams{});
}

void setFog(vtkActor* actor, const FogParams& fog) {
    setFogUniforms(actor->GetShaderProperty()->GetFragmentCustomUniforms(), fog);
}

vtkSmartPointer<vtkActor> makeFarSea() {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->InsertNextPoint(-1.0, -1.0, 0.0);
    points->InsertNextPoint(1.0, -1.0, 0.0);
    points->InsertNextPoint(1.0, 1.0, 0.0);
    points->InsertNextPoint(-1.0, 1.0, 0.0);
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType first[3] = {0, 1, 2};
    const vtkIdType second[3] = {0, 2, 3};
    cells->InsertNextCell(3, first);
    cells->InsertNextCell(3, second);
    auto quad = vtkSmartPointer<vtkPolyData>::New();
    quad->SetPoints(points);
    quad->SetPolys(cells);
    auto mapper = vtkSmartPointer<vtkOpenGLPolyDataMapper>::New();
    mapper->SetInputData(quad);
    mapper->ScalarVisibilityOff();
    mapper->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
    actor->UseBoundsOff(); // the clipping range is the surface's
    vtkShaderProperty* shaders = actor->GetShaderProperty();
    // The quad covers the window at the far end of the depth range, whatever the camera.
    shaders->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true,
                                        "//VTK::PositionVC::Impl\n"
                                        "  gl_Position = vec4(vertexMC.xy, 0.999999, 1.0);\n",
                                        false);
    // Each fragment's view ray (farForward + x farRight + y farUp for the normalised device
    // coordinates x, y) meets the plane y = 0 at the horizontal distance d = h |ray_xz| / -ray_y
    // from the camera at height h; rays that rise see the sky, whose colour goes from the horizon's
    // to the zenith's with the square root of the sine of their elevation.
    shaders->AddFragmentShaderReplacement(
        "//VTK::Light::Impl", true,
        "//VTK::Light::Impl\n"
        "  {\n"
        "    vec2 ndc = 2.0 * (gl_FragCoord.xy - farViewport.xy) / farViewport.zw - 1.0;\n"
        "    vec3 ray = farForward + ndc.x * farRight + ndc.y * farUp;\n"
        "    vec3 colour;\n"
        "    if (ray.y < 0.0) {\n"
        "      float d = max(farEyeHeight, 1e-3) * length(ray.xz) / -ray.y;\n"
        "      float q = d / fogLength;\n"
        "      colour = mix(seaFar, haze, 1.0 - exp(-(q * q) * (q * q)));\n"
        "    } else {\n"
        "      colour = mix(skyHorizon, skyZenith, sqrt(ray.y / length(ray)));\n"
        "    }\n"
        "    gl_FragData[0] = vec4(colour, 1.0);\n"
        "  }\n",
        false);
    return actor;
}

void setFarSea(vtkActor* farSea, vtkCamera* camera, const FogParams& fog, double x0, double y0,
               double width, double height) {
    vtkUniforms* uniforms = farSea->GetShaderProperty()->GetFragmentCustomUniforms();
    setFogUniforms(uniforms, fog);
    setColour(uniforms, "seaFar", fog.seaFar);
    setColour(uniforms, "skyHorizon", fog.skyHorizon);
    setColour(uniforms, "skyZenith", fog.skyZenith);
    double forward[3];
    double up[3];
    double right[3];
    camera->GetDirectionOfProjection(forward);
    camera->GetViewUp(up);
    // right = forward x up, up made orthogonal to forward: the camera's screen axes.
    right[0] = forward[1] * up[2] - forward[2] * up[1];
    right[1] = forward[2] * up[0] - forward[0] * up[2];
    right[2] = forward[0] * up[1] - forward[1] * up[0];
    const double rightLength =
        std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
    width = std::max(width, 1.0);
    height = std::max(height, 1.0);
    const double halfHeight = std::tan(0.5 * camera->GetViewAngle() * kPi / 180.0);
    const double halfWidth = halfHeight * width / height;
    float f[3];
    float r[3];
    float u[3];
    for (double& component : right) {
        component /= std::max(rightLength, 1e-12);
    }
    // up = right x forward
    const double trueUp[3] = {right[1] * forward[2] - right[2] * forward[1],
                              right[2] * forward[0] - right[0] * forward[2],
                              right[0] * forward[1] - right[1] * forward[0]};
    for (int i = 0; i < 3; ++i) {
        f[i] = static_cast<float>(forward[i]);
        r[i] = static_cast<float>(right[i] * halfWidth);
        u[i] = static_cast<float>(trueUp[i] * halfHeight);
    }
    uniforms->SetUniform3f("farForward", f);
    uniforms->SetUniform3f("farRight", r);
    uniforms->SetUniform3f("farUp", u);
    double eye[3];
    camera->GetPosition(eye);
    uniforms->SetUniformf("farEyeHeight", static_cast<float>(eye[1]));
    const float viewport[4] = {static_cast<float>(x0), static_cast<float>(y0),
                               static_cast<float>(width), static_cast<float>(height)};
    uniforms->SetUniform4f("farViewport", viewport);
}

} // namespace seastate::vis
