# Issue 17: an elevator lobby, a strong extended anomaly. The walk goes 15 m east to the
# doors, waits there 18 s at 1.6 m from the shaft, and walks back. The shaft's steel guide
# rails run through every storey, magnetised across their length by the Earth field (vertical
# lines of horizontal dipoles, 27 A m^2 per metre: a line of dipoles along its own length has
# no field outside it), and the cabin with its counterweight and motor steel (1700 A m^2)
# goes up and down the shaft every 24 s.
# The building's own field (indoor) lies under it.
name: elevator_lobby
description: Walk to an elevator, wait 18 s beside the moving cabin and its rails, walk back, indoors.
seed: 1
duration_s: 56
platform: walker
board: thesis2006
temperature_degC: 21.0
origin: {lat_deg: 47.3769, lon_deg: 8.5417, height_m: 408}
path:
  start: [0, 0, 0]
  yaw_deg: 0
  ramp_s: 2.0
  legs:
    - {to: [15, 0, 0], depart_s: 4.0, arrive_s: 17.0}
    - {to: [0, -1.0, 0], depart_s: 35.0, arrive_s: 52.0}
walker:
  tilt_wander_deg: 1.5
  yaw_wander_deg: 3.0
  still_until_s: 2.0             # the recording starts with the board at rest (gyro zero)
magnetic:
  environment: indoor
  label_threshold_deg: 2.0
  structures:
    - {from_m: [14.2, 1.6, -12], to_m: [14.2, 1.6, 12], moment_per_m_Am: [10, 25, 0], spacing_m: 0.25}   # guide rails
    - {from_m: [15.8, 1.6, -12], to_m: [15.8, 1.6, 12], moment_per_m_Am: [10, 25, 0], spacing_m: 0.25}
  moving:
    - {from_m: [15, 2.4, -9], to_m: [15, 2.4, 9], moment_Am2: [800, 0, -1500], start_s: 8, end_s: 20, repeat_s: 24}   # the cabin
reference_points:
  - {t_s: 0, sigma_m: 0.02}
  - {t_s: 56, sigma_m: 0.02}
v0_mps: [0, 0, 0]
