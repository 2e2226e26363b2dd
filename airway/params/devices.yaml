# The intubation devices of Haggerty 2023, Ch. 5, as everting vine bodies.
# The dissertation gives no dimensions for either design; every number here is
# chosen [U] to be consistent with what it does give: a hand pump of 35 kPa
# (Sec. 5.2.2), a soft internal tube delivered through the secondary body
# (Fig. 5.1E; a 7 mm ID ETT, about 9.6 mm OD, so the intubating bodies are
# 12 mm), three design-1 sizes (Fig. 5.2) and one design-2 size (Sec. 5.2.3).
devices:
  time_step_ms: 2.0
  tools_time_step_ms: 4.0        # design 2's seating: at 2 and 4 ms the 31 cadavers of airway-attempt's
                                 # seed 0 gave the same outcome each (2026-12-15), at 4 ms in 0.6 of the CPU
  segment_mass_g: 0.5            # raised above the skin's for a stable discrete step
  contact_stiffness_n_per_m: 2.0e4
  pump:
    limit_kpa: 35.0              # Sec. 5.2.2
    flow_cm3_per_s: 40.0         # [U] a bulb of ~40 cm3 squeezed about once a second
    dead_volume_cm3: 30.0        # [U] hose and housing
  design1:
    # Fixed from the design description (Sec. 5.2.2, Figs. 5.1-5.4) before any mannequin or
    # cadaver run; none of these numbers was set from the results of a set it is scored on.
    mouthpiece_exit_cm: 1.5      # [U] the body leaves the mouthpiece just behind the incisors it
                                 # datums on (Fig. 5.4A: the mouthpiece houses the body material)
    branch_angle_deg: 50.0       # [U] "branches anteriorly" (Fig. 5.1E, 5.3); no angle printed
    primary:                     # grows along the palate, turns down the PPW, blocks the esophagus
      diameter_cm: 1.4           # [U] wider than the 1.2 cm secondary it carries with the tube
      length_cm: 20.0            # [U] past the largest size's 15.1 cm ITG well into the esophagus
      segment_length_cm: 1.0     # discretization of the Drake chain, not a property of the body
      yield_pressure_kpa: 4.0    # [U] a thin film near the Ch. 2 tail's 3.2 kPa (tail.yaml)
      hold_tension_n: 0.15       # [U] the tail plus the soft internal tube it pulls (Fig. 5.1D)
      capstan_mu: 0.15           # [U] near the Ch. 2 tail's 0.17 (tail.yaml)
      bending_stiffness_n_m2: 0.05   # [U] a 1.4 cm body at the pump's pressures
      extensibility_mm_per_s_kpa: 60.0   # [U] slower than the Ch. 2 film: it drags the tube
      straight_cm: 1.0           # [U] preformed spline (Sec. 5.2.2 "the best spline for the
      turn_deg: -90.0            # primary body"): a gentle turn down into the pharynx that
      turn_radius_cm: 4.0        # meets the PPW at a glancing angle for any oral depth
    secondary:                   # carries the soft internal tube into the trachea
      diameter_cm: 1.2           # 7 mm ID ETT, about 9.6 mm OD, inside (see the header)
      length_cm: 8.0             # [U] glottis to mid-trachea, with margin
      segment_length_cm: 1.0     # discretization of the Drake chain
      yield_pressure_kpa: 6.0    # [U] above the primary's, so the primary everts first (Fig. 5.3B)
      hold_tension_n: 0.3        # [U] the tail plus the tube's drag through the branch
      capstan_mu: 0.2            # [U] near the Ch. 2 tail's 0.17, one more bend
      bending_stiffness_n_m2: 0.02   # [U] a 1.2 cm body, "passively deforming" (Fig. 5.1E)
      extensibility_mm_per_s_kpa: 60.0   # [U] as the primary
      straight_cm: 1.0           # [U] preformed: leaves the primary at branch_angle_deg, then
      turn_deg: 50.0             # turns back by the same angle, down into the trachea
      turn_radius_cm: 1.5        # [U]
    # How far above the size's ITG (along the body, from the incisors) the secondary leaves the
    # primary. Sec. 5.2.2 gives only the rule: step (v) "branched at the appropriate depth
    # anteriorly into the trachea", sizes indexed by ITG. Derived from the secondary's own
    # preformed path, so that its turn ends, aligned with the trachea, at the size's ITG: the
    # descent of that path, straight_cm cos(branch_angle) + turn_radius_cm sin(branch_angle)
    # = 1.0 cos 50 + 1.5 sin 50 = 1.79 cm (the primary's cutting of the corner is not
    # counted: the sizes are defined on the ITG path). Not measured: the study's `window`
    # part reports the window in trucorp_normal and never writes this file.
    branch_lead_cm: 1.8
    sizes:                       # ITG each size is centred on (cm): three +/-1.5 cm windows
      small: 9.1                 # (Sec. 5.2.2) tiling the ITG prior of population.yaml (mean
      medium: 12.1               # 12.08, SD 1.36 cm) to 99.7 %; the study `airway-attempt`
      large: 15.1                # recomputes them from that prior, not from any attempt
  design2:
    # Chosen from the design description (Sec. 5.2.3) and marked [U]. Two were changed while
    # the Drake tools were built, after single attempts showed a mechanical conflict (see
    # introducer_seat_cm and assembly_aim_deg); none was set from a success rate, and the
    # 300-cadaver draw that airway-attempt scores design 2 on was first run after all were fixed.
    introducer_seat_cm: 1.0      # [U] the introducer's stop: its tip indexes on the oropharyngeal wall this far below
                                 # the oral axis, above a leaning epiglottis' tip (1.5 cm landed on it in Drake)
    throw_cm: [1.0, 8.0]         # [U] the assembly's slide beyond the introducer's tip (its max is the slide's stop)
    tool_radius_cm: 0.4          # [U] rounded tips of introducer and assembly (a ~8 mm rod)
    tool_mass_g: 300.0           # [U] each tool with the share of the hand and forearm that moves with it
    track_b_cm: [0.9, 2.4]       # [U] the assembly's track anterior of the PPW: 0.9 cm (clear of the oral floor's end)
                                 # down to 1.8 cm below the oral axis, then 2.4 cm, a little past the CT
                                 # vallecula-to-PPW distance (1.65 F, 2.08 M cm; population.yaml), so it lands on the fold
    track_rise_cm: [1.8, 3.0]    # [U] the track turns toward the tongue base between these depths below the oral axis
    track_stiffness_n_per_m: 1000.0  # [U] a polymer track flexing ~4 mm under the ~4 N of a wedged-open tongue
    assembly_aim_deg: 15.0       # [U] the hand leans the assembly into the tongue base (square to the track, 0 deg,
                                 # left it wedged between fold and flap in Drake and the flap unlifted)
    push_limit_n: 6.0            # [U] bi-stable snap force; laryngoscopy uses 20-35 N (airway-data 1.3)
    lift_lever_cm: 1.0           # [U] glossoepiglottic fold about the hinge (a lever on the flap in Drake)
    lift_needed_deg: 25.0        # [U] closed-form estimate and surrogate only: the exit passes under a flap lifted this far
    sheath_offset_cm: [-0.5, 0.75] # [U] exit below and posterior of the epiglottis hinge
    sheath_angle_deg: 60.0       # (the snap swings it under the lifted flap), aimed into the inlet
    sheath:
      diameter_cm: 1.2
      length_cm: 8.0
      segment_length_cm: 1.0
      yield_pressure_kpa: 6.0
      hold_tension_n: 0.3
      capstan_mu: 0.2
      bending_stiffness_n_m2: 0.02
      extensibility_mm_per_s_kpa: 60.0
      straight_cm: 1.5
      turn_deg: 60.0             # turns back down the trachea
      turn_radius_cm: 1.2
