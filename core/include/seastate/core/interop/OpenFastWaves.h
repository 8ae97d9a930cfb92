// Inputs for OpenFAST's SeaState module (HydroDyn's waves): WaveMod 7 wave components (.Comp),
// WaveMod 5 elevation (.Elev) and WaveMod 6 kinematics on OpenFAST's grid (docs/interop.md).
#pragma once

#include <seastate/core/evaluation/Kinematics.h>
#include <seastate/core/interop/ToolWaves.h>

#include <array>
#include <string>
#include <vector>

namespace seastate::core {

/// OpenFAST's wave time settings: WaveTMax (s) and WaveDT (s).
struct OpenFastTiming {
    double waveTMax = 3600.0; ///< (s)
    double waveDt = 0.25;     ///< (s)
};

/// The time steps N = WaveTMax / WaveDT of WaveMod 5 and 6, checked as OpenFAST needs them: a
/// whole, even N with N / 2 a product of primes <= 23 (OpenFAST's PSF(., 9); any other N makes
/// it pad or change the record). Throws std::invalid_argument naming WaveTMax and WaveDT and the
/// nearest N that works.
long long openFastSteps(const OpenFastTiming& timing);

/// WaveMod 7 `.Comp`: one line per component: w (rad/s), H = 2 a (m), heading (deg, 0 = +X,
/// (-180, 180]), phase psi (deg, [0, 360)). OpenFAST sums eta = sum H/2 cos(w t - k . X + psi)
/// (a crest at the origin at t = 0 for psi = 0), so psi = -phi. Throws std::invalid_argument
/// when a w is not an integer multiple of 2 pi / waveTMax (to 1e-6 of the step) or two share
/// one multiple (OpenFAST refuses both): `--frequencies periodic` with that period avoids them.
std::string openFastComponents(const std::vector<ToolWave>& waves, double waveTMax);

/// WaveMod 5 `.Elev`: t (s) and the elevation (m) at (0, 0) at every WaveDT from 0 to WaveTMax.
std::string openFastElevation(const std::vector<ToolWave>& waves, const OpenFastTiming& timing);

/// OpenFAST's wave kinematics grid (SeaState input file: NX, NY, NZ, X_HalfWidth, Y_HalfWidth,
/// Z_Depth): 2 NX - 1 nodes over [-X_HalfWidth, X_HalfWidth], 2 NY - 1 over Y, and NZ nodes at
/// Z = Z_Depth (cos(n dtheta) - 1), dtheta = pi / (2 (NZ - 1)), the deepest first.
/// The defaults (3 x 3 x 5 nodes) keep an hour at WaveDT 0.25 s under limits::kMaxToolValues.
struct OpenFastGrid {
    int nx = 2;
    int ny = 2;
    int nz = 5;
    double xHalfWidth = 10.0; ///< (m)
    double yHalfWidth = 10.0; ///< (m)
    double zDepth = 20.0;     ///< (m)
};

/// The grid's nodes (X, Y, Z) (m) in OpenFAST's order: X fastest, then Y, then Z (deepest
/// first). Throws std::invalid_argument naming the field out of range.
std::vector<std::array<double, 3>> openFastGridNodes(const OpenFastGrid& grid);

/// The eight WaveMod 6 files, in the order of `openFastKinematicsExtensions`: after a 13-line
/// header, per time step 0..N (WaveDT apart) one line per (Y, Z) row of NX values, the rows Y
/// fastest then Z, as OpenFAST's UserWaves reads them (the `.Elev`: NY lines of NX). Values are
/// SeaState's Eulerian linear kinematics (Kinematics::atPoint) at the nodes, in OpenFAST's frame
/// (Vx = u, Vy = -w, Vz = v); a node above the surface at a time step is written "dry", which
/// OpenFAST reads as out of the water. `kinematics` holds the components with the tool's time
/// origin already applied. Throws std::invalid_argument for a bad timing or grid.
std::vector<std::string> openFastKinematics(const Kinematics& kinematics, const OpenFastGrid& grid,
                                            const OpenFastTiming& timing);

/// ".Vxi", ".Vyi", ".Vzi", ".Axi", ".Ayi", ".Azi", ".DynP", ".Elev".
const std::array<const char*, 8>& openFastKinematicsExtensions();

} // namespace seastate::core
