# The seed's gyro calibration recording (Table 4.6): the board lies still on a cart for 30 s.
# (The seed's 413 deg and 600 deg from double integration correspond to the turn ending about
# 4.6 s and 6.7 s before the end of its 20 s and 40 s recordings; the turns here end there.)
name: gyro_static_calibration
description: "The seed's gyro calibration recording (Table 4.6): the board lies still on a cart for 30 s."
seed: 1
duration_s: 30
platform: trolley
board: {preset: thesis2006, unit: seed-board}   # one board for every study recording: the seed used one
temperature_degC: 25.88
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 1.0
  legs: []
trolley:
  floor_tilt_deg: 0.0
  heading_wander_deg: 0.0
  vibration_rms_mps2: 0.0
reference_points:
  - {t_s: 0, sigma_m: 0.01}
