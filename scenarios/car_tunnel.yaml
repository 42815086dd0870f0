# The seed's future work (BOARD.md sec 8): a car. Once round an 800 m x 300 m block at
# 15 m/s (54 km/h; corners of 60 m radius with 30 m clothoids: 3.8 m/s^2 lateral), the board
# in a dashboard holder, the body rolling 4 deg per g, the road shaking it. A 60 s tunnel
# takes GNSS away (fixes 0.1 s late when present).
name: car_tunnel
description: A car at 15 m/s round an 800 m x 300 m block, the board in a dashboard holder, through a 60 s tunnel.
seed: 1
duration_s: 160
physics_dt_s: 0.002             # the 15 Hz holder and the road vibration: 10 ms leaves 18 cm over 60 s
platform: car
board: thesis2006
temperature_degC: 18.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0                     # the first side runs east
  ramp_s: 6.0
  route: {shape: rectangle, length_m: 800, width_m: 300, corner_radius_m: 60, transition_m: 30, laps: 1, speed_mps: 15.0, depart_s: 3.0}
walker:
  still_until_s: 2.0
car:
  body_tilt_deg_per_g: 4.0
  road_tilt_deg: 0.3
  vibration_rms_mps2: 0.8
gnss:
  enabled: true
  rate_hz: 1
  white_sigma_h_m: 0.5
  white_sigma_v_m: 1.0
  correlated_sigma_h_m: 1.5
  correlated_sigma_v_m: 3.0
  correlation_time_s: 60
  start_utc_s: 36000
  latency_s: 0.1
  outages:
    - {start_s: 62, end_s: 122}    # the tunnel
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 160, sigma_m: 0.02}
v0_mps: [0, 0, 0]
