# seastate_core: the physics of SeaState. Depends on the C++ standard library, Eigen and FFTW
# (double precision, the grid evaluator's non-uniform FFT path).
seastate_embed_text("${CMAKE_CURRENT_BINARY_DIR}/generated/SeaStatesCsv.cpp"
                    "${PROJECT_SOURCE_DIR}/data/sea_states.csv" seaStatesCsv)

add_library(seastate_core
  src/spectra/ComponentSet.cpp
  src/common/CsvText.cpp
  src/spectra/Diagnostics.cpp
  src/grid/GridCoverage.cpp
  src/grid/GridSpacing.cpp
  src/spectra/Dispersion.cpp
  src/spectra/EffectiveSpectrum.cpp
  src/evaluation/Kinematics.cpp
  src/evaluation/KinematicsVolume.cpp
  src/common/Limits.cpp
  src/measured/MeasuredSpectrum.cpp
  src/evaluation/NonUniformFft.cpp
  src/evaluation/NufftGrid.cpp
  src/spectra/Quadrature.cpp
  src/common/NumberText.cpp
  src/interop/OpenFoamWaves.cpp
  src/interop/OlaFlowWaves.cpp
  src/interop/OpenFastWaves.cpp
  src/common/Quoted.cpp
  src/records/RecordStatistics.cpp
  src/evaluation/ReferenceEvaluator.cpp
  src/common/ResourceEstimate.cpp
  src/session/Scenario.cpp
  src/spectra/SeaParams.cpp
  src/spectra/SeaStateTable.cpp
  src/spectra/Spectrum.cpp
  src/measured/SpectrumText.cpp
  src/spectra/Spreading.cpp
  src/evaluation/SurfaceEvaluator.cpp
  src/evaluation/SurfaceFields.cpp
  src/evaluation/PointKernel.cpp
  src/evaluation/ProductKernel.cpp
  src/evaluation/ProductKernelAvx512.cpp
  src/evaluation/WorkerPool.cpp
  src/interop/ToolWaves.cpp
  src/grid/ViewGrid.cpp
  src/spectra/WaveComponent.cpp
  src/records/WaveGauge.cpp
  src/interop/Waves2FoamWaves.cpp
  src/interop/WecSimWaves.cpp
  src/wind/WindModel.cpp
  src/wind/WindModelRecords.cpp
  src/wind/WindSchedule.cpp
  src/session/SeaSession.cpp
  src/session/SessionEdits.cpp
  src/session/SessionRecord.cpp
  src/records/GaugeRecords.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/generated/SeaStatesCsv.cpp"
)
add_library(SeaState::core ALIAS seastate_core)
target_include_directories(seastate_core
  PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(seastate_core PUBLIC Eigen3::Eigen Threads::Threads)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(seastate_core PRIVATE PkgConfig::FFTW3)
# The evaluator runs its own threads (WorkerPool); Eigen must not start any inside them.
target_compile_definitions(seastate_core PRIVATE EIGEN_DONT_PARALLELIZE)
seastate_configure_target(seastate_core)
seastate_unity_build(seastate_core)
