# The seed's temperature calibration (sec 4.3.1, Table 4.2/4.4): the board lies flat and
# still for 60 s at 25.88 degC. Simulate indoor and outdoor with the same seed: the same
# power-up, the board carried outdoors running (the procedure assumes unchanged offsets).
name: static_indoor
description: "Board at rest, flat, 60 s at 25.88 degC (the seed's temperature calibration)."
seed: 1
duration_s: 60
platform: trolley
board: {preset: thesis2006, unit: seed-board}   # one board for every study recording: the seed used one
temperature_degC: 25.88
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  legs: []
trolley:
  floor_tilt_deg: 0.0
  heading_wander_deg: 0.0
  vibration_rms_mps2: 0.0
reference_points:
  - {t_s: 0, sigma_m: 0.01}
