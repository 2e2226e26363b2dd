# Parameters of the `vine-sim` study: the Drake vine robot checked against the
# closed forms of Ch. 2-3. Units are in the key names.

# true: give both robots the calibrated tail (mu_c, C and the yield force
# F_y, as Y = F_y / A), overriding their values below. The tail defaults to
# plants/vine/tail.yaml (the Ch. 2 wrap-test fit); a `tail:` section with
# capstan_mu, hold_tension_n and yield_force_n overrides it.
tail_constants_from_chapter2: true

# The Fig. 3.2 operating sequence (a Scenario YAML), relative to studies/params/.
sequence_scenario: vine_scenarios/fig3_2_sequence.yaml

ldpe_robot:                      # the 2.4 cm LDPE robot of Ch. 2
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

srm_robot:                       # the 75 mm ripstop robot of Ch. 3
  diameter_cm: 7.5
  segment_count: 70
  segment_length_cm: 5.0
  segment_mass_g: 2.0
  yield_pressure_kpa: 0.329      # replaced by F_y / A when tail constants come from Ch. 2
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

wrap:                            # Table 2.1 setup: 9.25 cm cylinder
  cylinder_diameter_cm: 9.25
  wraps_pi: [0, 1, 2, 3, 4]
  iterations: 12
  probe_s: 0.2

transverse:                      # Fig. 2.5 grid; the test pressure is chosen well above yield
  pressure_kpa: 15.0
  free_length_cm: [15.24, 22.86, 30.48, 38.10]
  incidence_deg: [10.0, 20.0, 30.0, 40.0]
  duration_s: 0.3

peg_course:                      # Sec. 3.6.1
  row_gap_cm: 30.0
  peg_spacing_cm: 28.0
  peg_diameter_cm: 5.0           # chosen, as in the srm study
  lead_cm: 30.0
  max_pegs: 4
  srm_tip_gap_cm: 20.0
  iterations: 8
  probe_s: 0.2

srm_threshold:
  body_length_cm: 100.0
  ramp_kpa_per_s: 0.5
  max_kpa: 2.0

retraction:
  pressure_kpa: 1.0
  duration_s: 10.0
  pull_margin: 3.0               # the reel pulls 3x P A / 2 + F_I
  pegs: 2

workspace:                       # (L1 cm, hinge deg) samples; the SRM's front starts at the tip
  samples: [[50.0, 60.0], [30.0, -90.0], [70.0, 30.0], [40.0, 110.0]]
  grow_kpa: 0.40                 # above growth onset, below the SRM's advance threshold
  settle_s: 1.5
  grow_s: 3.0

speed:
  segments: [30, 100]
  pressure_kpa: 4.0
  duration_s: 1.0

recording:
  pegs: 3
  pressure_kpa: 0.45
  duration_s: 2.0

anchored:                        # eq. 3.11 with one obstacle; chosen geometry
  supported_cm: 40.0
  support_deg: 45.0
  free_cm: 20.0
  hinge_deg: -60.0
  peg_radius_cm: 2.5
