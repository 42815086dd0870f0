# Issue 17's false-alarm control for the street walks (tram_passing, magnet_attached,
# car_passing_fast): the same 60 m walk outdoors with no source. Every flag is a false alarm.
name: street_control
description: The 60 m street walk with no magnetic source (false-alarm control), outdoors.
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
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 56, sigma_m: 0.02}
v0_mps: [0, 0, 0]
