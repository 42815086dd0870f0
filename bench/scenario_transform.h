#pragma once
// Scenario transforms for metamorphic tests: the same walk turned to face another way, or
// carried to another place on Earth. A correct estimator scores the same on both (within
// the statistics of the seeds), because nothing it may rely on changes: the physics is the
// same walk rotated, and only the Earth's field and gravity differ with the place.
#include "bench/scenario.h"

namespace navbench::bench {

// The scenario turned by `deg` counter-clockwise (seen from above) about the vertical
// through the path's start: headings, leg end points, waypoints, the stated start velocity
// and the magnetic sources (positions and moments) turn with it; board-carried magnets
// and everything in the board frame stay. The Earth's field does not turn, so a source's
// moment meets it at another angle and makes another disturbance (the slow truck's largest
// heading effect: 16 deg facing east, 9 deg turned by 90): detection scores on turned walks
// with sources are not expected to match (docs/disturbance.md).
Scenario turned(Scenario scenario, double deg);

// The scenario moved so that its ENU origin is at (lat_deg, lon_deg); heights stay.
Scenario moved(Scenario scenario, double lat_deg, double lon_deg);

}  // namespace navbench::bench
