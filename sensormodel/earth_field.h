#pragma once
// The Earth's magnetic field at the scenario's place. First cut: the WMM2025 value at
// Zurich on 2026.0 (../shared/data/README.md: N 21535.6, E 1334.3, D 43278.6 nT), which is
// where every scenario so far is placed; GeographicLib's MagneticModel replaces it when
// the WMM model files are generated (issue 4).
#include "common/frames.h"

namespace navbench::sensormodel {

inline Vec3 zurich_2026_field_n_uT() { return {1.3343, 21.5356, -43.2786}; }  // ENU (uT)

}  // namespace navbench::sensormodel
