# Numbers stated in D. A. Haggerty, "Design, Modeling, and Control of Soft
# Robots" (dissertation, 2023), keyed by study and metric key. They fill the
# "dissertation" column of the reports and never enter a computation.
#
# Each entry may say how a row is judged (studies/report.py, row_status):
#   tolerance: relative difference still counted as reproduced (default 0.10);
#   bound: upper | lower, when the text states a limit ("under 30 s", "up to 3 m");
#   not_reproducible: why the text does not allow the number to be recomputed;
#   status: what agreement means when it was put in by hand (default: the row
#     is a prediction, and agreement reads "reproduced"):
#       calibrated       a parameter was fitted to this same printed number;
#       by construction  the row cannot differ (a definition, a closed form's
#                        exponent, a limit the model enforces);
#       target           the printed number is a design target or requirement.

vine-environment:
  capstan_mu_15g: {paper: 0.222, source: "Sec. 2.4.1"}
  capstan_mu_20g: {paper: 0.245, source: "Sec. 2.4.1"}
  capstan_mu_mean: {paper: 0.234, source: "Sec. 2.4.1"}
  tail_tension_0g_n: {paper: 0.0824, source: "Sec. 2.4.1"}
  axial_pcr_25cm_kpa: {paper: 27.689, source: "Table 2.2, measured mean", status: calibrated}  # wall thickness fitted to this measured row
  axial_pcr_printed_25cm_kpa: {paper: 29.418, source: "Table 2.2, predicted", not_reproducible: "the printed prediction does not follow eq. 2.9 with one wall thickness (it falls like L^-1.6, the equation like L^-2)"}
  scale_lowest_pressure_diameter_cm: {paper: 2.4, source: "Sec. 2.5.2"}
  scale_4p86_bursts_at_first_buckle: {paper: true, source: "Sec. 2.5.2, Fig. 2.9"}
  scale_fraction_of_burst_1p62_2p4: {paper: [0.65, 0.65], source: "Sec. 2.5.2 (~65 %)"}
  inverted_tail_burst_revolutions: {paper: 3, source: "Sec. 2.5.3"}
  rolled_tail_max_revolutions: {paper: 6, source: "Sec. 2.5.3"}
  compliance_peak_pressure_ratio: {paper: 7, source: "Sec. 2.5.1 (nearly 7)"}

srm:
  spool_diameter_mm_for_2p4m: {paper: 42, source: "Sec. 3.5.1"}
  spool_length_m_42mm: {paper: 3, source: "Sec. 3.5.2 (reel of up to 3 m)", bound: upper}
  min_robot_diameter_mm: {paper: 68, source: "Sec. 3.5.1", status: calibrated}  # frame allowance = 68 - 42 mm
  # P_max is back-solved so that both torque specifications hold at 68 mm.
  reel_torque_nm: {paper: 0.30, source: "Sec. 3.5.1", status: calibrated}
  steer_torque_nm: {paper: 0.84, source: "Sec. 3.5.1", status: calibrated}
  spool_length_scaling_exponent: {paper: 2, source: "Sec. 3.5.1 (L ~ r^2)", status: by construction}  # closed form
  reel_torque_scaling_exponent: {paper: 3, source: "Sec. 3.5.1 (~ r^3)"}
  steer_torque_scaling_exponent: {paper: 3, source: "Sec. 3.5.1 (~ r^3)", status: by construction}  # pi P r^3
  srm_advance_threshold_kpa: {paper: 0.41, source: "Sec. 3.6.3, predicted; measured 0.39 +/- 0.04"}
  srm_advance_threshold_sd_kpa: {paper: 0.04, source: "Sec. 3.6.3, SD of the measured threshold"}
  peg_pressure_ratio_srm_630deg: {paper: 1, source: "Sec. 3.6.1, Fig. 3.6 (roughly constant)"}
  orientation_range_max_deg: {paper: 110, source: "Sec. 3.6.4 (model, Fig. 3.5)"}
  orientation_range_near_obstacle_deg: {paper: 130, source: "Sec. 3.6.4, measured"}
  orientation_range_away_deg: {paper: 80, source: "Sec. 3.6.4, measured"}
  constant_curvature_orientations_per_point: {paper: 1, source: "Sec. 3.4.3"}
  constant_curvature_max_orientations: {paper: 2, source: "Sec. 3.4.3 (near an obstacle)"}

vine-sim:
  # The simulated SRM of VineSimulation moves by eq. 3.9 as a rule, and the tail's
  # tension is eq. 3.1's capstan law of the joint angles (tail_friction_model:
  # capstan), so these rows repeat the closed forms: by construction until the
  # tail's friction comes from contact. The srm_body part's SRM is a body held by
  # friction; its rows below are predictions.
  srm_threshold_sim_kpa: {paper: 0.39, source: "Sec. 3.6.3, measured 0.39 +/- 0.04 (predicted 0.41)", status: by construction}
  # The SRM as a body held by friction (srm_body part): a prediction, from the
  # text's strip-pull friction, not from the measured threshold.
  srm_threshold_drake_kpa: {paper: 0.39, source: "Sec. 3.6.3, measured 0.39 +/- 0.04 kPa, five tests"}
  # The text's prediction; 2 (0.65 + 0.30) N / A of the 75 mm body is 0.430 kPa:
  # the printed 0.41 is what those forces give at a 76.8 mm diameter.
  srm_threshold_eq39_kpa: {paper: 0.41, source: "Sec. 3.6.3, eq. 3.9's prediction as printed; the text's 0.65 N and 0.30 N give 0.430 kPa on the 75 mm body, 0.41 on a 76.8 mm one"}
  srm_mass_g: {paper: 337.5, source: "Sec. 3.5.2", status: by construction}  # the body's input mass, read back
  retraction_srm_full_length: {paper: true, source: "Sec. 3.3, 3.7", status: by construction}
  retraction_base_reel_buckles: {paper: true, source: "Sec. 3.2 (ref. 68)", status: by construction}
  # Table 2.1 in Drake with the capstan tail: the constants (mu_c, C, the diameter)
  # are fitted to this table, so the Drake rows repeat that fit.
  wrap_drake_pressure_kpa: {paper: [[4.615, 5.828, 8.543, 13.101], [5.882, 9.145, 14.917, 20.106], [3.552, 4.900, 6.387, 9.076]], source: "Table 2.1 (rows 15 g, 20 g, 0 g; wraps 1-4 pi)", status: by construction}
  wrap_drake_rmse_kpa: {paper: null, source: "Table 2.1, 12 points", status: by construction}
  wrap_closed_form_rmse_kpa: {paper: null, source: "Table 2.1, 12 points", status: by construction}
  wrinkling_moment_ratio_half_pressure: {paper: 0.5, source: "eq. 2.4 (M = pi P R^3, linear in P)", status: by construction}  # the cap is the model's effort limit; the run reads it back
  # A prediction: the body's EI comes from a film datasheet (vine_sim.yaml axial.membrane),
  # nothing is fitted to Table 2.2; each length within 15 % (issue 18's MAPE bound).
  axial_pcr_drake_kpa: {paper: [27.689, 15.763, 9.993, 6.170, 4.654], source: "Table 2.2, measured, 4 repeats", tolerance: 0.15}

arm-plant:
  # Each arm's muscle force factor is fitted to its stated curvature.
  r1_max_curvature_deg: {paper: 110, source: "Sec. 4.3.5", status: calibrated}
  r2_max_curvature_deg: {paper: 180, source: "Sec. 4.3.5", status: calibrated}
  r1_time_to_max_deflection_s: {paper: 0.5, source: "Fig. 4.7 (under half a second)", bound: upper}
  r2_time_to_max_deflection_s: {paper: 0.5, source: "Fig. 4.7 (under half a second)", bound: upper}
  training_samples_5min: {paper: 18000, source: "Sec. 4.3.1", status: by construction}  # 60 Hz x 300 s
  valve_model: {paper: regulator, source: "Sec. 4.3.5 and App. A (Festo VEAB regulators)", status: by construction}
  # Fig. 4.8C is "sigmoidal"; a line fits a sigmoid poorly (issue 20: R^2 <= 0.95).
  r1_static_map_linear_r2: {paper: 0.95, source: "Fig. 4.8C (sigmoidal deflection response)", bound: upper, tolerance: 0.0}
  r2_max_curvature_any_input_deg: {paper: 180, source: "Sec. 4.3.5 (approximately 180 deg fully actuated)"}

arm-koopman:
  r2_delays_help: {paper: true, source: "Sec. 4.2.6, Fig. 4.5"}
  r2_monomials_help: {paper: false, source: "Sec. 4.2.6, Fig. 4.4"}
  r1_modes_1_5hz_state_only: {paper: 0, source: "Fig. 4.8A (no transient dynamics captured)"}
  delay_error_monotone_to_5: {paper: true, source: "Fig. 4.13A"}
  monomial_best_gain_pct: {paper: 0, source: "Fig. 4.13A (no improvement to order 4)"}
  minutes_to_converge: {paper: 1, source: "Fig. 4.13A"}
  # The circle amplitudes are chosen for these deflections (arm_koopman.yaml).
  circle_deflection_low_deg: {paper: 15, source: "App. A, Fig. A.2", status: calibrated}
  circle_deflection_medium_deg: {paper: 25, source: "App. A, Fig. A.2", status: calibrated}
  circle_deflection_high_deg: {paper: 110, source: "App. A, Fig. A.2", status: calibrated}
  fit_time_s: {paper: 0.5, source: "Abstract of Sec. 4.3 (as little as 0.5 s; under 1 s)", bound: upper}
  pipeline_time_s: {paper: 3, source: "Movie S4 (model and controller, about 3 s)", bound: upper}
  # Sec. 4.2.5 keeps every training input inside the valves' active region.
  sec42_training_saturated_fraction: {paper: 0, source: "Sec. 4.2.5 (inputs within u in [0.3, 0.85], the active region for the valves)", bound: upper, status: target}

arm-control:
  peak_tip_speed_mps: {paper: 1.52, source: "Sec. 4.3.3, Table 4.1"}
  peak_tip_accel_mps2: {paper: 11.6, source: "Sec. 4.3.3, Table 4.1"}
  speed_to_length_per_s: {paper: 3.23, source: "Sec. 4.3.3"}
  max_curvature_closed_loop_deg: {paper: 110, source: "Sec. 4.3.1-4.3.3 (Robot 1, over 110 deg)"}
  r1_closed_loop_deflection_deg_max: {paper: 110, source: "Sec. 4.3.5, Table 4.1, Movie S1 (Robot 1, low to high deflection)", bound: lower}
  r2_closed_loop_deflection_deg_max: {paper: 180, source: "Movie S5 (Robot 2, nearly 180 deg, tracked across the range)", bound: lower}
  lqr_share_rises_with_frequency: {paper: true, source: "Fig. 4.9 (right)"}
  zero_delays_stable: {paper: false, source: "Fig. 4.13B"}
  delays_needed: {paper: 2, source: "Fig. 4.13B"}
  training_minutes_needed: {paper: 5, source: "Fig. 4.13B"}
  model_and_controller_build_s: {paper: 3, source: "Movie S4 (about 3 s)", bound: upper}
  linearization_lqr_stable: {paper: false, source: "Figs. 4.8, 4.13B (the state-only, \"simple linearized\" model did not stabilize)"}

airway-attempt:
  size_centers_cm: {paper: null, source: "Fig. 5.2 (three sizes; centres not printed)"}
  size_coverage: {paper: 0.997, source: "Sec. 5.2.2 (three sigma of adults)", bound: lower, status: target}
  branch_window_half_cm: {paper: 1.5, source: "Sec. 5.2.2 (within +/-1.5 cm of the tracheal opening, mannequin average)"}
  mannequin_fps_trucorp_normal: {paper: 1.0, source: "Table 5.1 (20/20)"}
  mannequin_fps_trucorp_difficult1: {paper: 0.95, source: "Table 5.1 (19/20)"}
  mannequin_fps_trucorp_difficult2: {paper: 0.90, source: "Table 5.1 (18/20)"}
  mannequin_fps_laerdal_normal: {paper: 0.90, source: "Table 5.1 (18/20)"}
  mannequin_fps_laerdal_difficult: {paper: 0.95, source: "Table 5.1 (19/20)"}
  mannequin_fps_mean: {paper: 0.94, source: "Table 5.1"}
  mannequin_fps_per: {paper: [1.0, 0.95, 0.90, 0.90, 0.95], source: "Table 5.1 (20/20, 19/20, 18/20, 18/20, 19/20)"}
  mannequin_epiglottis_cm: {paper: null, source: "Table 5.1 (an elongated epiglottis; no lengths printed)"}
  fastest_time_s_mannequin: {paper: 6, source: "Sec. 5.2.2 (successes in as little as 6 s)"}  # a time, compared as one
  successes_over_35kpa: {paper: 0, source: "Sec. 5.2.2 (all successes under the 35 kPa hand pump)", status: by construction}  # the pump cannot exceed its limit
  design1_cadaver_fps: {paper: 0.667, source: "Sec. 5.2.3 (early cadaver tests of the mannequin design: 4 of 6)"}
  design2_cadaver_fps_31: {paper: 0.871, source: "Table 5.2 (27/31; broadened success)"}
  design2_cadaver_fps: {paper: 0.871, source: "Table 5.2 (27/31; broadened success)"}
  median_time_s_design2: {paper: 30, source: "Sec. 5.2.3 (under 30 s to deploy on average)", bound: upper}

airway-sweep:
  weighted_average_fps_target: {paper: 0.93, source: "eq. 5.1 (0.88 x 0.95 + 0.08 x 0.85 + 0.04 x 0.65)", status: target}
  device_weighted_fps: {paper: 0.93, source: "eq. 5.1 (the device's target)", bound: lower, status: target}
  resume_lost_attempts: {paper: 0, source: "requirement (issue), not the dissertation", status: target}
  resume_duplicate_attempts: {paper: 0, source: "requirement (issue), not the dissertation", status: target}
  worker_count_invariant: {paper: true, source: "requirement (issue), not the dissertation", status: target}
