# Parameters of the `arm-control` study (Haggerty 2023, Sec. 4.3, Figs. 4.9-4.13, App. A).
arms_file: null
# The arms to run, from the arms file: the first gets every part of the study,
# each further one the full circle grid, the moving target and the workspace
# tour (Robot 2 with only its parameter set changed, Movie S5). Add a name to run it.
arms: [robot1, robot2]
rate_hz: 60.0
markers:                         # per arm; an arm not listed gets a backbone marker every third segment
  robot1: {layout: backbone, count: 4, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  robot2: {layout: muscles, count: 5, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
training:                        # Sec. 4.3.5: steps of random magnitude to the regulators,
  steps: 30                      # each held until the tip is slower than settle_speed_mps for
  hold_s: 10.0                   # settle_s, at most hold_s (Robot 2 rings for ~5 s at its
                                 # 0.1 damping ratio); one episode = 30 x 10 s = 5 minutes
  settle_s: 1.0
  co_contraction: complementary
  levels: duty                   # uniform commands (on the regulators, uniform set points)
  hold: settle
  settle_speed_mps: 0.01
# Step levels per arm (an arm not listed: training.levels). Tried for Robot 2 with its
# controller below (seed 0, full run; uniform duty cycles, kept: most bent settled training
# pose 122 deg, largest angle held within 30 mm on the workspace tour 115 deg, worst circle
# error 15.2 % of the radius): `sector` (a uniform bending direction and magnitude, a shared
# co-contraction floor in what the magnitude leaves) bends the settled poses to 143 deg but
# holds 97 deg (the targets at 99 and 110 deg missed by 63 and 113 mm), circles 17.9 %; the
# same without the floor 144 / 95 deg, 17.8 %; with the floor and 10 minutes (2 episodes)
# 143 / 82 deg, 16.6 %. More bent training poses fit the model over a wider range and the
# controller then holds the bent targets worse, so Robot 2 keeps uniform duty cycles. Why,
# from gain_check_duty below (sector with the floor, 5 minutes, against uniform): the model's
# steady tip move at the bent pose turns 116 deg off the plant's (uniform: 70), so there the
# feedback pushes the tip the wrong way, and the pregain's input for the 147 deg rest tip
# rests the plant at 95 deg, 183 mm off (uniform: 118 deg, 134 mm). Past about 120 deg more
# pressure curls the tip up and back toward the axis (muscle 1 from 0.85 to 1.0 moves it
# 36 mm in and 79 mm up; from 0.2 to 0.35, 83 mm out and 42 mm up), and a model linear in
# the input fitted across that turn averages the two responses.
training_levels: {}
training_episodes:               # per arm (an arm not listed: 1 episode)
  robot1: 2                      # 10 minutes, for the training-minutes sweep (Fig. 4.13B)
# The dissertation's controller (Sec. 4.3.5): 2 delays, 5 minutes, diagonal Q on
# the whole lifted state, the reference repeated in the delay slots.
dissertation: {delays: 2, training_minutes: 5.0, q_tip: 1.0, q_other: 1.0, r: 3.0,
               reference: tiled}
# Beyond it: the reference's own history in the delay slots, Q on the tip only.
improved: {delays: 2, training_minutes: 5.0, q_tip: 1.0, q_other: 0.0, r: 1.0,
           reference: history}
# Robot 2's own controller (Movie S5: Robot 2 under the same method, its parameters its own).
# The dissertation's set above is its first attempt, reported beside it. Tried, in order
# (worst circle error in % of the radius over 100 and 220 mm at 0.1, 0.5, 1.1 Hz / largest
# angle held within 30 mm on the workspace tour; seed 0, 5 minutes of steps): the
# dissertation's set 64 % (full 3 x 6 grid) / 113 deg; the same with the tip map below
# 60 % / 115; and with the map: history reference, r 3: 29 % / 115; r 1: 15 % / 115;
# r 0.3: 8 % / 116; r 0.1: 16 % / 19 (the bent holds are lost); r 0.3 with 1 delay
# 9 % / 114, with 3 delays 8 % / 51; tiled reference, r 0.3: 43 % / 84; Q on the tip only,
# r 0.01: 12 % / 85. Before the map, 10 minutes of steps instead of 5 left the held-target
# error at 16-18 mm (the marker offset), so the 5 minutes stay.
# Chosen: the smallest r on the factor-3 ladder whose next step down still holds the
# tour (a step of margin): r 1, history reference (a tiled reference looks stationary to
# the LQR, which then damps the circling it is asked for), 2 delays, Q on every entry.
arm_controllers:
  robot2: {delays: 2, training_minutes: 5.0, q_tip: 1.0, q_other: 1.0, r: 1.0,
           reference: history}
# Arms whose controller's tip marker is off the tip: Robot 2's last LED sits on a muscle,
# 16 mm from the tip, so its controller is handed the marker's position for each tip
# reference (a polynomial of this degree in the tip, fitted to the settled training
# samples, 1.4 mm RMS); without it the marker is held on the target and the tip 16 mm off.
tip_map_degree: {robot2: 2}
# Robot 2's first attempt (the dissertation's controller, the tip reference as it is) on one
# circle at the slowest and fastest frequency, on the plant and on its own Koopman model
# (the full grid's first attempt: 64 % at worst, the workspace tour 113 deg; full run of
# main c717a9f).
first_attempt_radius_mm: 180.0
first_attempt_frequencies_hz: [0.1, 1.1]
prediction_horizon_s: 0.25       # the model's multi-step error along the first attempt's circles
lqi_weight: 0.01                 # integrator weight of the LQI baseline
circle_radii_mm: [100, 180, 220]   # Fig. 4.9; null: 45, 80 and 100 % of each arm's reach
circle_frequencies_hz: [0.1, 0.3, 0.5, 0.7, 0.9, 1.1]
circle_hold_s: 2.0               # held at the start point before circling
circle_min_s: 5.0                # at least one revolution and this long
baseline_frequencies_hz: [0.1, 0.5, 1.1]
pointing_targets: 6              # static targets for Fig. 4.13B and the steady-state errors
pointing_hold_s: 3.0
pointing_radii_mm: [50, 200]     # targets' radii range; null: 20-90 % of the arm's reach
hold_jitter_mm: 2.0               # "held": the tip RMS-jitters less than this about its mean
sweep_delays: [0, 1, 2, 3, 5]    # Fig. 4.13B
sweep_minutes: [1, 2, 5, 10]
disturbance_force_n: 3.0         # three tip impulses (Fig. A.5)
disturbance_duration_s: 0.1
disturbance_gap_s: 3.0
recovery_tolerance_mm: 10.0
moving_speed_mps: 0.8            # Fig. 4.10: a pole moved at over 0.7 m/s
moving_duration_s: 15.0
contact_radius_mm: 30.0          # the tip "touches" the pole within this distance
linearization_hold_s: 4.0       # each static target under the direct linearization's LQR
# Movies S1 and S5: held targets across the whole workspace, from the least to the
# most bent settled training pose; a target counts as reached within the tolerance.
workspace_targets: 8
workspace_hold_s: 3.0
workspace_ramp_s: 1.0
workspace_tolerance_mm: 30.0
# Targets beyond the training's most bent settled pose (122 deg for Robot 2): the arm's rest
# under one muscle held at 0.85 and at 1.0 (127 and 147 deg), each held for
# workspace_beyond_settle_s from the straight pose; the tour asks for them last.
workspace_beyond_duty:
  robot2: [[0.85, 0.0, 0.0], [1.0, 0.0, 0.0]]
workspace_beyond_settle_s: 6.0
# Does the controller's model move the tip the plant's way where the arm is bent? Rest poses
# of the plant under two commands a step apart, near straight (mild) and strongly bent (bent),
# each held workspace_beyond_settle_s from the straight pose, against the model's steady move
# for the same step: the angle between the two moves (over 90 deg, the feedback drives the tip
# away from where the plant would go).
gain_check_duty:
  robot2: {mild: [[0.2, 0.0, 0.0], [0.35, 0.0, 0.0]], bent: [[0.85, 0.0, 0.0], [1.0, 0.0, 0.0]]}
