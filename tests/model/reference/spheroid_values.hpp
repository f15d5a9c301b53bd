// Converged MFS values for the prolate spheroids near the wall, so tests need not re-solve them.
#pragma once

#include <array>

namespace tl::model::reference {

// mfs_spheroid() with 2048 sources (128 rings × 16 per half ring, source_depth 0.6), D = 1,
// moments about the centre, S = π D²/4, L = the length; the stream along +x. Each agrees with
// the 1152-source solution to 1.3e-5 relative in Cs at gap/D 0.05 and to < 2e-7 elsewhere
// (the convergence is re-measured by test_model_reference_heavy, MfsConvergence.*): they are
// good to at least 2e-5, a hundredth of the tightest goal they judge.
struct SpheroidNearWall {
  double l_over_d, gap_over_d, pitch_deg;
  double cs, cm;
};

inline constexpr std::array<SpheroidNearWall, 10> kSpheroidNearWall = {{
    {6, 0.05, 0, 0.1911249, 0.0},
    {6, 0.1, 0, 0.1526126, 0.0},
    {6, 0.2, 0, 0.1077092, 0.0},
    {6, 0.5, 0, 0.05049049, 0.0},
    {8, 0.05, 0, 0.1536072, 0.0},
    {8, 0.1, 0, 0.1251460, 0.0},
    {8, 0.2, 0, 0.09125699, 0.0},
    {8, 0.5, 0, 0.04629869, 0.0},
    {6, 0.2, 5, 0.1040131, 0.1175282},
    {6, 0.2, -5, 0.1040131, -0.1175282},
}};

}  // namespace tl::model::reference
