# The seed's future work (BOARD.md sec 8): a circle. Two laps of a 15 m radius circle at
# 1.2 m/s (a steady 4.6 deg/s turn), board held flat and facing along the circle.
name: walk_circle
description: Two laps of a 15 m radius circle, hand-held, 1.2 m/s, GNSS.
seed: 1
duration_s: 165
platform: walker
board: thesis2006
temperature_degC: 18.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0                     # the first side runs east
  ramp_s: 2.0
  route: {shape: circle, radius_m: 15, laps: 2, speed_mps: 1.2, depart_s: 3.0}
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
  - {t_s: 165, sigma_m: 0.02}
v0_mps: [0, 0, 0]
