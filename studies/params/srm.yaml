# Parameters of the `srm` study (Haggerty 2023, Ch. 3). Units are in the key
# names; values the text does not state are marked "chosen" with a reason.

design:                          # Sec. 3.5.1-3.5.2
  target_length_m: 2.4
  skin_thickness_um: 71.0        # silicone-urethane impregnated ripstop nylon
  skin_diameter_mm: 75.0
  srm_diameter_mm: 70.0          # the reel sits across the SRM, so its width is at most this
  reel_bar_diameter_mm: 3.0      # steel rod
  packing_fraction: 0.572        # Sec. 3.6.2: measured packing vs the folded-tail limit
  design_spool_diameter_mm: 42.0 # the text's spool, evaluated with the exact arc length
  # Chosen: drivetrain and frame around the spool. The text gives only the
  # result (68 mm robot for a 42 mm spool); we take the difference, 26 mm.
  frame_allowance_mm: 26.0
  design_robot_diameter_mm: 68.0 # the text's minimum robot diameter, used for the torques
  # Chosen: the text never states P_max. 7 kPa is the pressure at which both
  # of its torque specifications (eqs. 3.6 and 3.8) hold at 68 mm; it is
  # also several times the SRM advance threshold, as operation requires.
  max_operating_pressure_kpa: 7.0
  motor_rated_torque_nm: 2.5     # XYZrobot a1-16, reel and hinge
  scaling_diameters_mm: [20.0, 30.0, 45.0, 68.0, 100.0, 150.0]

srm_contact:                     # Sec. 3.6.3: Mark-10 gauge, 5 trials each
  friction_force_mean_n: 0.65
  friction_force_sd_n: 0.05
  inversion_force_mean_n: 0.30
  inversion_force_sd_n: 0.05
  monte_carlo_samples: 20000

peg_course:                      # Sec. 3.6.1 and Fig. 3.6
  row_gap_cm: 30.0
  peg_spacing_cm: 28.0
  max_pegs: 4                    # 90 + 3 x 180 = 630 deg
  peg_diameter_cm: 5.0           # chosen; not stated
  lead_cm: 30.0                  # chosen: straight run to the first peg
  # Chosen: tail between the SRM's reel and the tip while it grows (the SRM's
  # 215 mm length is the scale).
  srm_tip_gap_cm: 20.0

# The Ch. 3 robots' yield and tail constants are not given: the peg course
# uses the calibrated tail of plants/vine/tail.yaml (the Ch. 2 wrap-test fit
# and yield force). A `tail:` section here or in --params overrides it, e.g.
# tail: {capstan_mu: 0.2, hold_tension_n: 0.1, yield_force_n: 1.5}

workspace:                       # Sec. 3.4.3, Figs. 3.4-3.5 and 3.10; lengths are fractions of L_max
  total_length: 1.0
  device_limits_deg: [-105.0, 120.0]   # Sec. 3.5.2
  model_limits_deg: [-105.0, 105.0]    # Fig. 3.4
  # The SRM's rigid 150 mm distal segment lies beyond the hinge: 0.15 / 2.4 m.
  min_last_length: 0.0625
  # Chosen: one obstacle on the base line at 30 % of L_max, holding a 45 deg
  # bend (the text: theta_1 is known and constant for an obstacle).
  obstacle_distance: 0.3
  obstacle_support_deg: 45.0
  x_range: [-0.6, 1.0]
  y_range: [-0.6, 0.9]
  grid_step: 0.02
  phi_step_deg: 1.0
  # Chosen before computing: a point just past the obstacle on its support
  # side, one behind it on the other side, and one near the lateral extent.
  target_near: [0.35, 0.15]
  target_away: [0.15, -0.25]
  target_extent: [0.1, -0.42]
  l1_fractions: [0.0, 0.33, 0.66]      # Fig. 3.4's SRM positions
  constant_curvature_max_bend_deg: 270.0
  samples: 4000
