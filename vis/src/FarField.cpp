// The fog of the sea's far field, as shader replacements of VTK's polydata mapper.
#include "FarField.h"

#include <vtkActor.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkShaderProperty.h>
#include <vtkUniforms.h>

namespace seastate::vis {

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
        "    float fog = smoothstep(fogRange.x, fogRange.y, distance(seaPlaneMC, fogCentre));\n"
        "    float row = clamp((gl_FragCoord.y - skyRows.x) / skyRows.y, 0.0, 1.0);\n"
        "    vec3 sky = mix(skyBottom, skyTop, row);\n"
        "    gl_FragData[0].rgb = mix(gl_FragData[0].rgb, sky, fog);\n"
        "  }\n",
        false);
    setFog(actor, FogParams{});
}

void setFog(vtkActor* actor, const FogParams& fog) {
    vtkUniforms* uniforms = actor->GetShaderProperty()->GetFragmentCustomUniforms();
    const float centre[2] = {static_cast<float>(fog.centreX), static_cast<float>(fog.centreZ)};
    const float range[2] = {static_cast<float>(fog.start), static_cast<float>(fog.end)};
    const float rows[2] = {static_cast<float>(fog.viewportY),
                           static_cast<float>(fog.viewportHeight > 0.0 ? fog.viewportHeight : 1.0)};
    uniforms->SetUniform2f("fogCentre", centre);
    uniforms->SetUniform2f("fogRange", range);
    uniforms->SetUniform2f("skyRows", rows);
    uniforms->SetUniform3f("skyBottom", fog.skyBottom);
    uniforms->SetUniform3f("skyTop", fog.skyTop);
}

} // namespace seastate::vis
