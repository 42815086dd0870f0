# The seed's Table 4.8 set-up: the board turned 90 deg about z, recorded for 20 s.
# (The seed's 413 deg and 600 deg from double integration correspond to the turn ending about
# 4.6 s and 6.7 s before the end of its 20 s and 40 s recordings; the turns here end there.)
name: gyro_turn_20s
description: "The seed's Table 4.8 set-up: the board turned 90 deg about z, recorded for 20 s."
seed: 1
duration_s: 20
platform: trolley
board: {preset: thesis2006, unit: seed-board}   # one board for every study recording: the seed used one
temperature_degC: 25.88
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 1.0
  legs:
    - {to: [0, 0, 0], yaw_deg: 90, depart_s: 15.4, arrive_s: 17.9}   # turns 90 deg during the 2 s before
trolley:
  floor_tilt_deg: 0.0
  heading_wander_deg: 0.0
  vibration_rms_mps2: 0.0
reference_points:
  - {t_s: 0, sigma_m: 0.01}
