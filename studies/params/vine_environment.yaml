# Parameters of the `vine-environment` study (Haggerty 2023, Ch. 2).
# Units are in the key names; the study converts to SI. Measured data are the
# dissertation's tables; every value the text does not give is marked
# "chosen" or "fitted" with its reason.

yield_pressure:            # Sec. 2.4.1: 27 trials, Dwyer 626 transmitter
  mean_kpa: 3.210
  sd_kpa: 0.509
  min_kpa: 2.301
  max_kpa: 4.036
  trials: 27

wrap_test:                 # Table 2.1 and Fig. 2.4; 9.25 cm cylinder, 4 tests per cell
  wrap_angle_pi: [1.0, 2.0, 3.0, 4.0]          # wrap angle in units of pi rad
  loaded_mass_g: [15.0, 20.0]
  loaded_pressure_kpa:
    - [4.615, 5.828, 8.543, 13.101]            # 15 g
    - [5.882, 9.145, 14.917, 20.106]           # 20 g
  unloaded_pressure_kpa: [3.552, 4.900, 6.387, 9.076]
  # The text does not state the wrap-test robot's diameter. null: fit it as
  # the diameter for which the Sec. 2.4.1 procedure fits all 12 points best.
  diameter_cm: null

transverse:                # Sec. 2.4.2 and Fig. 2.5
  diameter_cm: 2.4
  # Robot-wall friction is not given. Chosen: 0.3, typical static friction of
  # polyethylene film on smooth board and acrylic (0.2-0.4).
  wall_mu: 0.3
  free_length_cm: [15.24, 22.86, 30.48, 38.10]
  # The four tested angles appear only in Fig. 2.5; these are chosen to
  # straddle the predicted theta_min.
  incidence_deg: [10.0, 20.0, 30.0, 40.0]

axial:                     # Sec. 2.4.2, Table 2.2 and Fig. 2.6; LDPE, 4 repeats per length
  diameter_cm: 2.4
  youngs_modulus_mpa: 303.0                    # LDPE, refs [63, 64] of the text
  shear_modulus_mpa: 206.0
  buckle_length_cm: [25.4, 38.1, 50.8, 63.5, 76.2]
  measured_kpa: [27.689, 15.763, 9.993, 6.170, 4.654]
  printed_predicted_kpa: [29.418, 14.738, 9.472, 7.011, 5.668]

robot:                     # the LDPE robot of the path and design studies (an EvertingBody;
  diameter_cm: 2.4         # its yield, C and mu_c are replaced by the fits above)
  # Chosen: lower end of LDPE film tensile strength (8-30 MPa); the text gives
  # no burst data. Burst uses the wall thickness fitted to Table 2.2 with the
  # literature moduli unless wall_thickness_um is set.
  tensile_strength_mpa: 10.0
  wall_thickness_um: null

tortuous_path:             # Fig. 2.1 / 2.7 analogue; the real path's geometry is not given
  material_length_cm: 250.0
  step_cm: 1.0
  path:
    name: representative tortuous path
    sections:
      - {length_cm: 30, contact_angle_deg: 0, turn_deg: 90, label: "A head-on wall"}
      - {length_cm: 25, contact_angle_deg: 40, turn_deg: -50, label: "B glancing wall"}
      - {length_cm: 20, turn_deg: 90, turn_radius_cm: 10, label: "C guided bend"}
      - {length_cm: 35, contact_angle_deg: 10, turn_deg: -90, label: "D shallow wall"}
      - {length_cm: 30, contact_angle_deg: 60, turn_deg: 30, label: "E steep wall"}
      - {length_cm: 40, contact_angle_deg: 0, turn_deg: 90, label: "F head-on wall"}
      - {length_cm: 20, label: "end"}

all_axial_path:            # Figs. 2.8-2.9 analogue: every wall met head-on
  material_length_cm: 200.0
  step_cm: 1.0
  path:
    name: all-axial-buckle path
    sections:
      - {length_cm: 30, contact_angle_deg: 0, turn_deg: 90, label: "buckle 1"}
      - {length_cm: 30, contact_angle_deg: 0, turn_deg: -90, label: "buckle 2"}
      - {length_cm: 30, contact_angle_deg: 0, turn_deg: 90, label: "buckle 3"}
      - {length_cm: 30, contact_angle_deg: 0, turn_deg: -90, label: "buckle 4"}
      - {length_cm: 30, label: "end"}

scale:                     # Sec. 2.5.2 and Fig. 2.9
  diameters_cm: [1.62, 2.4, 4.86]
  # Yield force F_y is a material constant (Sec. 2.4.1, eq. 2.10's F_y / A),
  # so Y scales as (D_ref / D)^2 from the measured Y at the robot's diameter.
  yield_scaling_exponent: 2.0

tail:                      # Sec. 2.5.3 and Fig. 2.11: path between concentric cylinders
  mean_radius_cm: 10.0     # chosen; the cylinders' size is not given
  revolutions: 6.0
  bends_per_revolution: 16
  # Chosen: a loose-tail robot with material for 12 revolutions, so that its
  # tail lines the whole grown body over the 6-revolution test.
  inverted_material_revolutions: 12.0
  rolled_inverted_length_cm: 15.0              # Sec. 2.5.3
  # Chosen: the riding roll raises the tip's eversion pressure (the text says
  # so without a number).
  rolled_extra_pressure_kpa: 1.0

compliance:                # Sec. 2.5.1 and Fig. 2.8: 50 um silicone-impregnated ripstop nylon
  diameter_cm: 2.4         # chosen; not stated for this test
  # Chosen fabric membrane stiffnesses (modulus x thickness): tensile modulus
  # about 0.5 GPa, in-plane shear modulus about 6 MPa (about 1 % of tensile,
  # typical of a coated weave whose threads scissor), Poisson ratio 0.3.
  thread_stiffness_n_per_m: 25000.0
  weave_shear_stiffness_n_per_m: 300.0
  poisson_ratio: 0.3
  rigid_thread_angle_deg: 0.0                  # threads along the axis
  compliant_thread_angle_deg: 45.0             # on the bias
  shear_ratio_sweep: [0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
