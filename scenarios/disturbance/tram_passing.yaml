# Issue 17: a moving source. A 60 m walk east along a street while a tram (a large moment,
# 20000 A m^2 vertical and 6000 A m^2 along the track, as motors, bogies and body steel give) passes on the track 6 m to the
# north at 10 m/s. Outdoors (environment outdoor: a few tenths of a uT).
name: tram_passing
description: 60 m street walk while a tram passes 6 m away at 10 m/s, outdoors.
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
  moving:
    - {from_m: [200, 6, 0.5], to_m: [-100, 6, 0.5], moment_Am2: [6000, 0, -20000], start_s: 12, end_s: 42}
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 56, sigma_m: 0.02}
v0_mps: [0, 0, 0]
