# The seed's "free patterns" (BOARD.md sec 8) as a waypoint list: once round a campus block
# through five corners that turn by 60-95 deg, walked without stopping at 1.3 m/s with the
# board held flat; every corner is rounded (4 m arcs, 3 m clothoids). GNSS at 1 Hz; the
# start and the end are known points.
name: walk_waypoints
description: Once round a campus block through five waypoints without stopping, hand-held, 1.3 m/s, GNSS.
seed: 1
duration_s: 185
platform: walker
board: thesis2006
temperature_degC: 20.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]               # the first side runs east, to the first waypoint
  ramp_s: 2.0
  route:
    shape: polygon
    waypoints: [[60, 0, 0], [75, 40, 0], [20, 55, 0], [-10, 25, 0]]
    corner_radius_m: 4.0
    transition_m: 3.0
    speed_mps: 1.3
    depart_s: 3.0
walker:
  tilt_wander_deg: 1.0
  yaw_wander_deg: 0.5
  still_until_s: 2.0
gnss:
  enabled: true
  rate_hz: 1
  white_sigma_h_m: 0.5
  white_sigma_v_m: 1.0
  correlated_sigma_h_m: 1.5
  correlated_sigma_v_m: 3.0
  correlation_time_s: 60
  start_utc_s: 36000
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 185, sigma_m: 0.02}
v0_mps: [0, 0, 0]
