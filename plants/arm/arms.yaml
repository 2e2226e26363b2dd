# The two soft arms of Haggerty 2023, Ch. 4 (Sec. 4.2.3, 4.3.5, App. A).
# Values the text gives are marked with their section; the rest are chosen
# (with the reason) or fitted. A third arm is another named entry here.

robot2: &helical                 # the helical arm of Sec. 4.2.3, recycled as Robot 2
  name: robot2
  length_cm: 53.0                # Sec. 4.3.5
  segment_count: 12
  body_diameter_cm: 2.0          # Sec. 4.2.3
  body_mass_g: 12.0              # Sec. 4.2.3: arm with three muscles
  tip_mass_g: 40.0               # Sec. 4.2.3
  body_pressure_kpa: 100.0       # Sec. 4.2.4 / 4.3.5
  # Chosen: axial membrane stiffness of 30 denier sil-nylon along its threads,
  # about 30 kN/m (tensile modulus ~0.5-1 GPa at ~40 um); EI = E t pi r^3.
  membrane_stiffness_n_per_m: 30000.0
  # Chosen: the body's weave runs axially, so it is "torsionally compliant"
  # (Sec. 4.3.5): shear stiffness a tenth of the axial one.
  twist_membrane_stiffness_n_per_m: 3000.0
  twist: true
  damping_ratio: 0.1             # chosen: a light structural damping for coated fabric
  muscles:                       # three muscles with differing helical offsets (Sec. 4.2.3)
    - {angle_deg: 0.0, helix_deg: 20.0, diameter_cm: 1.25}
    - {angle_deg: 120.0, helix_deg: 30.0, diameter_cm: 1.25}
    - {angle_deg: 240.0, helix_deg: 40.0, diameter_cm: 1.25}
  antagonist_pairs: []           # the three helical muscles have no antagonists
  muscle_max_contraction: 0.35   # Sec. 4.3.5
  # Chosen: a stretched muscle is a strap along its threads (plants/arm/muscles.py).
  # The braid's threads at 45 deg would give ~1.2 kN per unit strain (30 kN/m
  # membrane over the muscle's circumference); 300 N keeps the strap well
  # below that bound, as the seams and the adhesive joints stretch first.
  muscle_strap_stiffness_n: 300.0
  # Fitted (plants.arm.calibration.fit_force_factor, calibrated): one muscle at
  # the top of the duty range, the others at the floor, bends the body 180 deg
  # (Sec. 4.3.5), with the strap, the mount joint driven and the regulators.
  muscle_force_factor: 0.343
  # App. A: Festo VEAB-L-26-D2-Q4-V1-1R1 proportional pressure regulators,
  # 0.01 to 2 bar output range; exhaust ports on vacuum (App. A).
  valve: regulator
  muscle_pressure_max_kpa: 200.0 # App. A: top of the 0.01-2 bar range
  regulator_min_kpa: 1.0         # App. A: bottom of the 0.01-2 bar range
  # Chosen: a lab vacuum pump's ~20 kPa absolute; the text gives no level.
  exhaust_pressure_kpa: -80.0
  # Sec. 4.3.5: the VEAB responds in under 10 ms; a first-order lag of 10 ms
  # is that bound. Not modelled: its 0.75 % full-scale accuracy and 0.4 %
  # repeatability (Sec. 4.3.5), under 2 kPa.
  valve_time_constant_ms: 10.0
  # App. A: the myRIO's 0-5 V, amplified to the valves' 0-10 V input: the
  # command spans the regulator's whole input.
  duty_range: [0.0, 1.0]
  # Chosen for speed (bench entry arm_schedules): a 2 ms plant step and the
  # valves and muscle force updated every 4 ms, held in between, keep the tip
  # of a 2 s full step within ~1.5 mm (Robot 2) and ~1.8 mm (Robot 1) RMS of
  # the 1 ms full-rate plant.
  time_step_ms: 2.0
  muscle_update_ms: 4.0
  discrete_contact_approximation: lagged
  # Chosen: SAP's exact per-axis limit. The cap on the moment's magnitude
  # (body_moment_cap: magnitude) is the better law but follows the bend one
  # step late; it takes the 2 ms / 4 ms schedule's full step 3.7-7.5 mm RMS
  # from the 1 ms plant, against 1.5-1.8 mm per axis (plants/arm/plant.py),
  # and Robot 2 needs muscle_force_factor 0.332 with it.
  body_moment_cap: per_axis
  # Non-adjacent segments collide: a sphere of the body's largest diameter at
  # each segment's middle (plants/arm/plant.py).
  self_contact: true
  contact_diameter_cm: 3.8       # Sec. 4.3.5: Robot 2's maximum diameter
  # Chosen: stiff enough that the muscles' few newtons press the fabric in
  # well under 1 mm; a light dissipation and fabric-on-fabric friction.
  contact_stiffness_n_per_m: 50000.0
  contact_dissipation_s_per_m: 2.0
  contact_friction: 0.5

robot1:
  <<: *helical
  name: robot1
  length_cm: 45.0                # Sec. 4.3.5
  body_diameter_cm: 3.25         # chosen: 6.25 cm maximum diameter = body + two 1.5 cm muscles
  body_mass_g: 60.0              # chosen: a larger body, four muscles and four tracker sets
  tip_mass_g: 0.0
  twist: false
  muscles:                       # two antagonistic pairs along the body
    - {angle_deg: 0.0, helix_deg: 0.0, diameter_cm: 1.5}
    - {angle_deg: 180.0, helix_deg: 0.0, diameter_cm: 1.5}
    - {angle_deg: 90.0, helix_deg: 0.0, diameter_cm: 1.5}
    - {angle_deg: 270.0, helix_deg: 0.0, diameter_cm: 1.5}
  antagonist_pairs: [[0, 1], [2, 3]]
  contact_diameter_cm: 6.25      # Sec. 4.3.5: body plus two inflated muscles
  muscle_force_factor: 0.588     # fitted likewise (calibrated), to 110 deg (Sec. 4.3.5)

helical_sec42:                   # the helical arm of Sec. 4.2 on its Clippard flow valves
  <<: *helical
  name: helical_sec42
  length_cm: 53.0                # the body of Robot 2 (Sec. 4.3.5 recycles it)
  # Sec. 4.2.4: an input and an exhaust proportional flow valve per muscle
  # (Clippard DV-2M-12), exhaust command v = 1 - u, exhausting to vacuum; each
  # valve's mean orifice is its duty cycle (plants/arm/muscles.py).
  valve: flow_pair
  muscle_pressure_max_kpa: 200.0 # Sec. 4.2.3: 60 L/min at 200 kPa supply
  duty_range: [0.3, 0.85]        # Sec. 4.2.4: the valves' active region
  # Robot 2's fitted force factor: at u = 0.85 the pair holds 192 kPa, not the
  # regulators' 200, so one muscle bends this arm 171 deg rather than 180.
