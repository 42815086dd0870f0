# The seed's "free patterns" (BOARD.md sec 8): a figure-eight of two 10 m lobes, left
# then right, joined by a 3 m clothoid, at 1.2 m/s, the board held freely (tilted and turned by
# tens of degrees). The lobes cross at a small angle so that the lap closes.
name: walk_figure_eight
description: One figure-eight of two 10 m lobes, hand-held, 1.2 m/s, GNSS.
seed: 1
duration_s: 115
platform: walker
board: thesis2006
temperature_degC: 18.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0                     # the first side runs east
  ramp_s: 2.0
  route: {shape: figure_eight, radius_m: 10, transition_m: 3.0, laps: 1, speed_mps: 1.2, depart_s: 3.0}
walker:
  hold: free                     # the hand turns and tilts the board as a person looking at a phone does
  free_tilt_deg: 20.0
  free_yaw_deg: 25.0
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
  - {t_s: 115, sigma_m: 0.02}
v0_mps: [0, 0, 0]
