# Issue 17: a sudden hard-iron change. On a 60 m street walk the user clips a phone with a
# magnetic case to the board at 25 s and leaves it there (a dipole fixed in the board frame,
# 3 mA m^2 at 4 cm: about 9 uT that turns with the board). Outdoors.
name: magnet_attached
description: 60 m street walk; a magnetic phone case clipped to the board at 25 s stays on, outdoors.
seed: 1
duration_s: 56
platform: walker
board: thesis2006
temperature_degC: 15.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 2.0
  legs:
    - {to: [60, 0, 0], depart_s: 4.0, arrive_s: 53.0}
walker:
  tilt_wander_deg: 1.5
  yaw_wander_deg: 3.0
  still_until_s: 2.0             # the recording starts with the board at rest (gyro zero)
magnetic:
  environment: outdoor
  label_threshold_deg: 2.0
  board_magnets:
    - {offset_b_m: [0.04, 0.02, 0.0], moment_b_Am2: [0.003, 0.0, 0.0], start_s: 25}
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 56, sigma_m: 0.02}
v0_mps: [0, 0, 0]
