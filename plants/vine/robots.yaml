# The Drake vine robots of Haggerty 2023, Ch. 2-3, by name (VinePlantParams).
# Units are in the key names. Their tail constants (hold_tension_n,
# capstan_mu) and yield are the robots' own estimates; a study that applies
# the calibrated tail of tail.yaml replaces them (Y = F_y / A at each
# robot's diameter).

ldpe:                            # the 2.4 cm LDPE robot of Ch. 2
  diameter_cm: 2.4
  segment_count: 60
  segment_length_cm: 2.0
  segment_mass_g: 0.5            # raised from the skin's ~0.13 g for the 2 ms step
  yield_pressure_kpa: 3.21       # Sec. 2.4.1
  hold_tension_n: 0.0733
  capstan_mu: 0.171
  extensibility_mm_per_s_kpa: 311.0   # Sec. 2.3.1: speed term 5 % of Y at 5 cm/s
  bending_stiffness_n_m2: 0.136  # pi R^3 E t with the fitted E t = 25.1 kN/m
  wrinkling_pressure_kpa: 10.0
  wall_friction: 0.3             # as in vine-environment
  time_step_ms: 2.0
  reel: base

srm:                             # the 75 mm ripstop robot of Ch. 3
  diameter_cm: 7.5
  segment_count: 70
  segment_length_cm: 5.0
  segment_mass_g: 2.0
  yield_pressure_kpa: 0.329      # replaced by F_y / A when a study applies tail.yaml
  hold_tension_n: 0.0733
  capstan_mu: 0.171
  extensibility_mm_per_s_kpa: 311.0
  bending_stiffness_n_m2: 4.16   # pi R^3 E t, same E t
  wrinkling_pressure_kpa: 1.0
  wall_friction: 0.3
  time_step_ms: 2.0
  reel: srm
  srm:
    proximal_cm: 10.0            # 80 mm in the text, rounded to segments
    distal_cm: 15.0
    friction_force_n: 0.65
    inversion_force_n: 0.30
    hinge_limits_deg: [-105.0, 120.0]
    motor_torque_nm: 2.5
    motor_gain_nm_per_rad: 20.0
    hinge_speed_deg_per_s: 90.0  # chosen: a hobby servo's speed
    reel_torque_nm: 2.5
    spool_radius_mm: 21.0
    advance_damping_n_s_per_m: 20.0   # chosen: sets only how fast the SRM travels
