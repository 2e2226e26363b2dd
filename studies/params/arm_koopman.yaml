# Parameters of the `arm-koopman` study (Haggerty 2023, Sec. 4.2.6, 4.3, App. A).
# Arms come from plants/arm/arms.yaml (or your own arms_file); data are
# simulated by the arm plants and cached.
arms_file: null
# The arms of Sec. 4.3, each trained on `training`; the first takes Robot 1's part
# (circles, delays vs minutes, App. A). One arm may take every part.
arms: [robot1, robot2]
# The arm of Sec. 4.2 (observables, modes, the reduced model and its LQR); null: the
# last of `arms`. (Sec. 4.2's helical arm on the Clippard flow pair: helical_sec42.)
sec42_arm: helical_sec42
rate_hz: 60.0
markers:                         # arms not listed: a backbone marker every third segment
  robot1: {layout: backbone, count: 4, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  robot2: {layout: muscles, count: 5, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  helical_sec42: {layout: muscles, count: 5, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
# Sec. 4.3.5: steps of random magnitude, each held until the motion settles
# (the simulated tip slower than settle_speed_mps for settle_s), at most hold_s;
# one episode = steps x hold_s = 5 minutes. Options, deviations from the text:
# hold: fixed (every step held hold_s), levels: pressure (uniform steady pressures),
# co_contraction: independent | floor.
training:
  steps: 30
  hold_s: 10.0                   # the cap: Robot 2 rings for ~5 s at its 0.1 damping ratio
  settle_s: 1.0
  co_contraction: complementary
  levels: duty
  hold: settle
  settle_speed_mps: 0.01
robot1_training_episodes: 2      # 10 minutes, for error vs training minutes (Fig. 4.13A)
robot2_training_episodes: 1      # 5 minutes of the last arm's steps (its workspace coverage)
# Sec. 4.2.5: 150 superimposed Gaussians and random steps inside the duty range
# (the text's 30 minutes shortened to 8 for the budget); the first half of each
# run trains, the second half validates.
sec42_gaussian_s: 240.0
sec42_steps: {steps: 40, hold_s: 6.0, settle_s: 1.0, co_contraction: independent}
step_floor_mm: 2.0               # Sec. 4.2.6 error: leave out samples that moved less
# Figs. 4.4-4.5 (Robot 2): training sample counts, monomial orders, delays
sample_counts: [1000, 2000, 4000, 8000, 12000, 18000]
monomial_orders: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
delays: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
early_delays: 10                 # Sec. 4.2.6: 10 delays, 495 lifted states
reduced_modes: 35                # Sec. 4.2.6
mode_counts: [5, 10, 20, 35, 50, 70, 100, 200]   # the error-vs-modes curve
# Fig. 4.1 bottom: LQR on the reduced model with the static pregain of Sec. 4.3.5 (fitted on
# the training half's settled steps), from rest to a held-out settled pose
rom_lqr_s: 8.0
rom_lqr_q_tip: 1.0               # Q = q C_tip^T C_tip on the tip marker (m^-2), R = rom_lqr_r I
rom_lqr_r: 1.0
# Fig. 4.13A (Robot 1): delays 0-10 and training minutes 1-10, on the circles
minutes: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
sweep_delays: [0, 1, 2, 3, 4, 5, 6, 8, 10]
control_delays: 2                # Sec. 4.3.5
control_minutes: 5.0
converged_within: 0.05           # minutes to converge: error within 5 % of its best
# Fig. A.2 (Robot 1): circles at six frequencies, two revolutions each, three deflections
circle_frequencies_hz: [0.1, 0.2, 0.4, 0.8, 1.0, 1.1]
circle_cycles: 2.0
circle_lead_s: 3.0
# Share of half the duty range; chosen for about 15, 25 and 110 deg of tip angle (App. A).
# On the regulators Robot 1's circles bend it 14.5, 23.4 and 101 deg at 0.15, 0.25 and
# 1.0 (measured on circle episodes of plants.arm.data); 110 deg is beyond a circle:
# at 1.0 one muscle of a pair is at full pressure, the other pair at half, co-contracting.
circle_amplitudes: {low: 0.155, medium: 0.27, high: 1.0}
