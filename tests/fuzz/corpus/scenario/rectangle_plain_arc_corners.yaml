# The aided INS's test of extrapolation (issue 14): the sports-field walk of walk_rectangle,
# with GNSS taken away for 60 s every three minutes (trees, a stand), so that the filter must
# carry its calibration and step length through each outage.
# The seed's future work (BOARD.md sec 8): a rectangle on a sports field. A person walks
# three laps of a 100 m x 60 m rectangle at 1.3 m/s withorig board held flat, facing along
# the route; the corners are rounded (3 m arcs, 2 m clothoids) so that the yaw rate never
# jumps. GNSS at 1 Hz in the open; the start and the end of every lap are known points.
name: walk_rectangle_outages
description: walk_rectangle with a 60 s GNSS outage every three minutes.
seed: 1
duration_s: 745
platform: walker
board: thesis2006
temperature_degC: 22.0           # carried out of a 22 degC building onto the field on a cold day:
ambient: [{t_s: 0, degC: 8.0}]   # the board cools towards 8 degC with its 5-minute time constant
thermal_time_constant_s: 300
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0                     # the first side runs east
  ramp_s: 2.0
  route: {shape: rectangle, length_m: 100, width_m: 60, corner_radius_m: 3.0, transition_m: 0.0, laps: 3, speed_mps: 1.3, depart_s: 3.0}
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
  outages:
    - {start_s: 120, end_s: 180}
    - {start_s: 300, end_s: 360}
    - {start_s: 480, end_s: 540}
    - {start_s: 620, end_s: 680}
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 745, sigma_m: 0.02}
v0_mps: [0, 0, 0]
