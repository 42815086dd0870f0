# The seed's future work (BOARD.md sec 8): running. Two laps of the sports-field rectangle
# at 3 m/s (cadence about 2.8 Hz, larger bob and surge than walking), board in the hand,
# corners of 5 m radius with 4 m clothoids. GNSS at 1 Hz in the open.
name: run_rectangle
description: Two laps of the 100 m x 60 m rectangle running at 3 m/s, board in the hand, GNSS.
seed: 1
duration_s: 225
physics_dt_s: 0.002            # running: the foot strikes need a finer step than walking (RK4)
platform: runner
board: thesis2006
temperature_degC: 18.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0                     # the first side runs east
  ramp_s: 2.0
  route: {shape: rectangle, length_m: 100, width_m: 60, corner_radius_m: 5.0, transition_m: 4.0, laps: 2, speed_mps: 3.0, depart_s: 3.0}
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
  - {t_s: 225, sigma_m: 0.02}
v0_mps: [0, 0, 0]
