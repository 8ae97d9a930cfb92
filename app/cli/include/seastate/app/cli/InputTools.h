// The tools `seastate export-inputs` writes for, as one name table (docs/interop.md).
#pragma once

#include <seastate/core/common/Names.h>

#include <array>

namespace seastate::app {

/// A target of `seastate export-inputs`.
enum class InputTool {
    OpenFastComponents, ///< OpenFAST SeaState WaveMod 7 (.Comp)
    OpenFastElevation,  ///< OpenFAST SeaState WaveMod 5 (.Elev)
    OpenFastKinematics, ///< OpenFAST SeaState WaveMod 6 (.Vxi ... .Elev)
    OlaFlow,            ///< olaFlow waveDict, waveType irregular
    Waves2Foam,         ///< waves2Foam irregular inletCoeffs
    WecSimSpectrum,     ///< WEC-Sim spectrumImport
    WecSimElevation,    ///< WEC-Sim elevationImport
    OpenFoam,           ///< OpenFOAM v1912 waveProperties, irregularMultiDirectional
};

} // namespace seastate::app

template <>
struct seastate::core::NameTable<seastate::app::InputTool> {
    using Tool = seastate::app::InputTool;
    static constexpr const char* kWhat = "tool";
    static constexpr std::array<NamedValue<Tool>, 8> kTable{{
        {Tool::OpenFastComponents, "openfast-components", "OpenFAST WaveMod 7 .Comp"},
        {Tool::OpenFastElevation, "openfast-elevation", "OpenFAST WaveMod 5 .Elev"},
        {Tool::OpenFastKinematics, "openfast-kinematics", "OpenFAST WaveMod 6 kinematics"},
        {Tool::OlaFlow, "olaflow", "olaFlow waveDict (irregular)"},
        {Tool::Waves2Foam, "waves2foam", "waves2Foam irregular inletCoeffs"},
        {Tool::WecSimSpectrum, "wecsim-spectrum", "WEC-Sim spectrumImport"},
        {Tool::WecSimElevation, "wecsim-elevation", "WEC-Sim elevationImport"},
        {Tool::OpenFoam, "openfoam", "OpenFOAM waveProperties (irregularMultiDirectional)"},
    }};
};
