# The seed's sensor board (2006 diploma thesis; numbers from ../shared/BOARD.md, which cites
# the thesis's sections, tables and equations). "derived" marks values computed from the
# thesis's numbers rather than printed there.
name: thesis2006
description: >
  ADXL320 accelerometers, NEC/TOKIN CG-L53 (x, y) and CG-L43 (z) rate gyros, Honeywell
  HMC1053 magnetometer, AD22103 temperature sensor, two gas sensors; 12-bit ADC, 0..2.5 V,
  logged as hexadecimal text at about 74.4 Hz.

# What an estimator may know: datasheets and the seed's published calibration.
datasheet:
  sample_rate_hz: 74.447     # 2829 samples in 38 s (BOARD.md sec 1, derived)
  adc:
    bits: 12                 # eq 3.1
    full_scale_V: 2.5        # 0..2.5 V, 0.6103515625 mV per count (eq 3.1)
  temperature:               # AD22103, eq 4.1-4.3, Table 4.1
    supply_V: 2.597
    ground_offset_V: 0.613
    offset_V: 0.25
    slope_V_per_degC: 0.028
    reference_supply_V: 3.3
  accel:                     # ADXL320, sec 3.3.4 and 4.3
    zero_counts: [2040, 2040, 1980]       # derived from Listing 5.1 and 140 counts/g
    counts_per_unit: 140                  # counts per g (sec 2.3)
    axis_sign: [1, 1, 1]
    temp_coeff_per_count: 1.60424176e-5   # aT, eq 4.12
    temp_cal_counts: 2261.013569          # T_cal, eq 4.12
    range: 5                              # +-5 g (Table 3.2)
    zero_sigma_counts: 8                  # derived, not measured: Listing 5.1's readings hold tilt and temperature
    misalignment_sigma_rad: 0.01          # cross-axis sensitivity +-2 % (ADXL320 datasheet) as 2 sigma
  gyro:                      # CG-L53 / CG-L43, sec 3.3.6 and 4.5
    zero_counts: [2039.0574, 2178.4546, 2048.2855]   # Table 4.6 (x, y, z)
    counts_per_unit: 1.0813                          # 0.66 mV per deg/s (Table 3.4, derived)
    axis_sign: [1, 1, 1]
    temp_coeff_per_count: 2.6652104e-5               # gT, eq 4.20 (eq 4.21 prints a typo)
    temp_cal_counts: 2261.0136
    range: 300                                       # deg/s, CG-L53 datasheet
    zero_sigma_counts: 5                             # Table 4.6 against 4.7: 2-9 counts between recordings
  mag:                       # HMC1053, sec 3.3.5 and 4.4
    zero_counts: [1530.25, 1493.125, 1424]   # Table 4.3 (x, y, z), eq 4.13
    counts_per_unit: 13.0                    # counts per uT (derived, rough: ~590 counts for ~0.475 gauss)
    axis_sign: [1, 1, -1]                    # Listing 5.1: z reads +579 counts flat under a downward field
    temp_coeff_per_count: 0
    temp_cal_counts: 2261.0136
    range: 600                               # +-6 gauss (datasheet)
    zero_sigma_counts: 4                     # Table 4.3's min/max calibration of this board
    scale_sigma: 0.05                        # the sensitivity above is derived from one reading (rough); the HMC1053's own tolerance and tempco on top

# The board's true imperfections, drawn per run; only the sensor model and the answer key
# see them.
errors:
  # In-run bias processes, misalignment and g-sensitivity: the parts' datasheets print no
  # Allan figures, so these are figures of the parts' class (2006 consumer MEMS accelerometers,
  # piezoelectric vibrating gyros), marked "class"; the rest cites the sheet or the seed.
  accel:
    noise_sigma_counts: 0.6        # white noise per sample (counts): 250 ug/rtHz over ~50 Hz plus ADC
    turn_on_bias_sigma_counts: 3.0 # zero-g offset spread between power-ups (counts)
    scale_error_sigma: 0.02        # relative sensitivity error, 1 sigma (ADXL320 +-10 % over parts)
    bias_instability: 7.0e-4       # g: 0.7 mg Allan floor / 0.664 (class)
    random_walk: 5.0e-6            # g/sqrt(s): 0.3 mg in an hour (class)
    misalignment_sigma_rad: 0.012  # cross-axis sensitivity +-2 % (datasheet) and z on a second part soldered upright
    nonlinearity_rel: 0.002        # 0.2 % of full scale (Table 3.2)
    scale_temp_coeff: 1.0e-4       # 1/degC: sensitivity drift 0.01 %/degC (Table 3.2)
    temp_coeff_rel_sigma: 0.1      # eq 4.12: one axis (z) of one board at two temperatures; other axes and boards differ
  gyro:
    noise_sigma_counts: 0.7
    turn_on_bias_sigma_counts: 4.0 # Table 4.6 vs 4.7: offsets move 2-9 counts between recordings
    scale_error_sigma: 0.03
    bias_instability: 0.05         # deg/s: 180 deg/h (class: vibrating ceramic rate gyros)
    random_walk: 3.0e-3            # deg/s/sqrt(s): 0.18 deg/s, 0.2 counts, in an hour (class)
    misalignment_sigma_rad: 0.01   # three parts (two CG-L53, one CG-L43) soldered separately
    g_sensitivity: 0.1             # deg/s per g (class)
    scale_temp_coeff: 1.0e-3       # 1/degC: sensitivity change with temperature +-15 % over the range (datasheet) as 3 sigma over 50 degC
    temp_coeff_rel_sigma: 0.05     # eq 4.20: the z gyro at two temperatures; 5 % is 0.1 counts per degC of zero drift left uncorrected
  mag:
    noise_sigma_counts: 1.0
    turn_on_bias_sigma_counts: 3.0
    scale_error_sigma: 0.03
    misalignment_sigma_rad: 0.005  # three bridges in one package (class)
    scale_temp_coeff_mean: -2.7e-3 # 1/degC: AMR sensitivity tempco about -2700 ppm/degC (HMC105x datasheet, typical)
    scale_temp_coeff: 2.0e-4       # 1/degC: part to part (class)
  clock:
    rate_ppm_sigma: 0     # the rate above is measured (2829 samples in 38 s): its error is already in it
    jitter_s: 0
  temperature:
    noise_sigma_counts: 0.5
  gas:
    mean_counts: [548, 617]        # Listing 5.1: about 0x224 and 0x269
    noise_sigma_counts: 3.0
