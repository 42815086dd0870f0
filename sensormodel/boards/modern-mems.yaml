# A current consumer board: TDK InvenSense ICM-42688-P 6-axis IMU (datasheet DS-000347)
# and ST LIS3MDL magnetometer (datasheet DocID024204), 16-bit digital outputs, written in
# the seed's log format (offset binary, zero input at 32768, up to four hex digits) at
# 100 Hz. The board keeps the seed's AD22103 on the temperature column, read at 16 bits.
# "datasheet" marks a number printed in the part's datasheet (typical values); "class"
# marks a value typical of parts of this class that the datasheet does not print (bias
# instability and random walk come from Allan plots, not datasheets).
name: modern-mems
description: >
  ICM-42688-P accelerometer (+-4 g, 8192 LSB/g) and gyro (+-250 deg/s, 131 LSB/(deg/s)),
  LIS3MDL magnetometer (+-4 gauss, 6842 LSB/gauss), 16-bit, 100 Hz.

datasheet:
  sample_rate_hz: 100
  adc:
    bits: 16
    full_scale_V: 2.5          # the temperature channel's ADC (V)
  temperature:                 # AD22103 as on the seed's board
    supply_V: 2.597
    ground_offset_V: 0.613
    offset_V: 0.25
    slope_V_per_degC: 0.028
    reference_supply_V: 3.3
  accel:
    zero_counts: [32768, 32768, 32768]
    counts_per_unit: 8192      # LSB per g at +-4 g (datasheet)
    axis_sign: [1, 1, 1]
    temp_coeff_per_count: 0    # no multiplicative eq 4.7 model: linear coefficients below
    temp_cal_counts: 0
    range: 4                   # +-4 g
    zero_sigma_counts: 82      # zero-g offset +-20 mg (datasheet) as 2 sigma
    misalignment_sigma_rad: 0.005  # cross-axis sensitivity +-1 % (datasheet) as 2 sigma
  gyro:
    zero_counts: [32768, 32768, 32768]
    counts_per_unit: 131       # LSB per deg/s at +-250 deg/s (datasheet)
    axis_sign: [1, 1, 1]
    temp_coeff_per_count: 0
    temp_cal_counts: 0
    range: 250                 # +-250 deg/s
    zero_sigma_counts: 33      # zero-rate offset +-0.5 deg/s (datasheet) as 2 sigma
  mag:
    zero_counts: [32768, 32768, 32768]
    counts_per_unit: 68.42     # 6842 LSB per gauss at +-4 gauss (datasheet), per uT
    axis_sign: [1, 1, 1]
    temp_coeff_per_count: 0
    temp_cal_counts: 0
    range: 400                 # +-4 gauss in uT
    zero_sigma_counts: 342     # 5 uT: an uncalibrated board's own hard iron (class, phone-like)
    scale_sigma: 0.02          # sensitivity tolerance and the board's soft iron, uncalibrated (class)

errors:
  accel:
    noise_density: 7.0e-5          # g/sqrt(Hz): 70 ug/sqrt(Hz) (datasheet)
    bias_instability: 4.0e-5       # g: 40 ug (class)
    random_walk: 1.0e-5            # g/sqrt(s) (class; large enough to show in a 3 h Allan plot)
    turn_on_bias_sigma_counts: 82  # 10 mg: zero-g offset +-20 mg (datasheet) taken as 2 sigma
    scale_error_sigma: 0.005       # sensitivity tolerance +-0.5 % (datasheet)
    misalignment_sigma_rad: 0.005  # cross-axis sensitivity +-1 % (datasheet) taken as 2 sigma
    nonlinearity_rel: 0.001        # +-0.1 % (datasheet)
    bias_temp_coeff: 1.5e-4        # g/degC: +-0.15 mg/degC (datasheet)
    scale_temp_coeff: 5.0e-5       # 1/degC: +-0.005 %/degC (datasheet)
    bandwidth_hz: 40               # anti-alias low-pass for 100 Hz output data rate
  gyro:
    noise_density: 0.0028          # deg/s/sqrt(Hz) (datasheet)
    bias_instability: 1.0e-3       # deg/s: 3.6 deg/h (class)
    random_walk: 2.0e-4            # deg/s/sqrt(s) (class)
    turn_on_bias_sigma_counts: 33  # 0.25 deg/s: zero-rate offset +-0.5 deg/s (datasheet) as 2 sigma
    scale_error_sigma: 0.005       # +-0.5 % (datasheet)
    misalignment_sigma_rad: 0.006  # cross-axis +-1.25 % (datasheet) as 2 sigma
    nonlinearity_rel: 0.001        # +-0.1 % (datasheet)
    g_sensitivity: 0.005           # deg/s per g (class)
    bias_temp_coeff: 0.005         # deg/s/degC: +-0.005 (datasheet)
    scale_temp_coeff: 5.0e-5       # 1/degC (class)
    bandwidth_hz: 40
  mag:
    noise_sigma_counts: 22         # 3.2 mgauss RMS (datasheet, X/Y, ultra-high performance)
    turn_on_bias_sigma_counts: 0
    scale_error_sigma: 0.01        # (class)
    hard_iron_sigma: 5.0           # uT: the board's own steel and currents (class, phone-like)
    soft_iron_sigma: 0.02          # (class)
    misalignment_sigma_rad: 0.005
  clock:
    rate_ppm_sigma: 5000           # 0.5 %: on-chip oscillators of this class hold their rate to about +-1 % (class)
    jitter_s: 0                    # samples on its own clock: no jitter in the data
  temperature:
    noise_sigma_counts: 8          # 0.3 mV at 38 uV per count
  gas:
    mean_counts: [8768, 9872]      # the seed's readings scaled to 16 bits (unused)
    noise_sigma_counts: 48
