# seastate_core: the physics of SeaState. Depends on the C++ standard library, Eigen and FFTW
# (double precision, the grid evaluator's non-uniform FFT path).
seastate_embed_text("${CMAKE_CURRENT_BINARY_DIR}/generated/SeaStatesCsv.cpp"
                    "${PROJECT_SOURCE_DIR}/data/sea_states.csv" seaStatesCsv)

add_library(seastate_core
  src/ComponentSet.cpp
  src/CsvText.cpp
  src/Diagnostics.cpp
  src/ExportEstimate.cpp
  src/GridSpacing.cpp
  src/Dispersion.cpp
  src/EffectiveSpectrum.cpp
  src/Kinematics.cpp
  src/KinematicsVolume.cpp
  src/Limits.cpp
  src/MeasuredSpectrum.cpp
  src/NonUniformFft.cpp
  src/NufftGrid.cpp
  src/Quadrature.cpp
  src/NumberText.cpp
  src/OpenFoamWaves.cpp
  src/OlaFlowWaves.cpp
  src/OpenFastWaves.cpp
  src/Quoted.cpp
  src/RecordStatistics.cpp
  src/ReferenceEvaluator.cpp
  src/ResourceEstimate.cpp
  src/Scenario.cpp
  src/SeaParams.cpp
  src/SeaStateTable.cpp
  src/Spectrum.cpp
  src/SpectrumText.cpp
  src/Spreading.cpp
  src/SurfaceEvaluator.cpp
  src/SurfaceFields.cpp
  src/PointKernel.cpp
  src/ProductKernel.cpp
  src/ProductKernelAvx512.cpp
  src/WorkerPool.cpp
  src/ToolWaves.cpp
  src/ViewGrid.cpp
  src/WaveComponent.cpp
  src/WaveGauge.cpp
  src/Waves2FoamWaves.cpp
  src/WecSimWaves.cpp
  src/WindModel.cpp
  src/WindModelRecords.cpp
  src/WindSchedule.cpp
  src/SeaSession.cpp
  src/SessionEdits.cpp
  src/SessionRecord.cpp
  src/GaugeRecords.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/generated/SeaStatesCsv.cpp"
)
add_library(SeaState::core ALIAS seastate_core)
target_include_directories(seastate_core PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(seastate_core PUBLIC Eigen3::Eigen Threads::Threads)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(seastate_core PRIVATE PkgConfig::FFTW3)
# The evaluator runs its own threads (WorkerPool); Eigen must not start any inside them.
target_compile_definitions(seastate_core PRIVATE EIGEN_DONT_PARALLELIZE)
seastate_configure_target(seastate_core)
