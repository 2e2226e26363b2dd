# Parameters of the `catch-throw` study (Haggerty 2023, Sec. 4.3.3, Figs. 4.11-4.12, Movie S3).
# Robot 1 and its Koopman-LQR design (plants.arm.station.ArmScenario): the
# dissertation's controller on the arm-control study's training (same seeds, so
# the episodes come from the same cache).
scenario:
  arm: robot1
  markers: {layout: backbone, count: 4, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  rate_hz: 60.0
  training: {steps: 50, hold_s: 6.0, settle_s: 1.0, co_contraction: complementary,
             levels: pressure}
  training_seeds: [1369798745, 2153889110]
  controller: {delays: 2, training_minutes: 5.0, q_tip: 1.0, q_other: 1.0, r: 3.0,
               reference: tiled}
ball: {mass_g: 3.7, diameter_cm: 4.0, capture_radius_cm: 3.0, hold_stiffness_n_per_m: 300.0,
       hold_damping_ratio: 0.7, string_length_cm: 60.0, string_stiffness_n_per_m: 300.0,
       string_damping_ratio: 0.3}
# Catch (Fig. 4.11): the swing's lowest point sits on the tip's reachable surface.
catch_radius_m: 0.12           # distance of the lowest point from the arm's axis
catch_trials: 20               # per direction
swing_deg: [15.0, 30.0]        # amplitude range
pivot_noise_mm: 5.0
ball_noise_mm: 0.5             # tracking noise of the measured ball state
lead_s: 0.4                    # the arm's time to reach the intercept
visible_radius_m: 0.5          # the ball is seen within this distance of the axis
catch_s: 4.0
reach_radius_m: 0.22           # the tip's reachable surface: up to this radius...
reach_tolerance_m: 0.01        # ... and this close to the bowl height
# Throw (Fig. 4.12): plan on the Koopman model, run open loop, correct by rollouts.
bins: [[0.35, 0.0], [0.0, -0.5]]   # bin centres (x, y), m (two locations, Fig. 4.12)
bin_height_m: -1.0                 # rim height (the mount is at z = 0)
bin_radius_m: 0.05
throw_trials: 10                   # per bin
bin_jitter_m: 0.03                 # each trial's bin moves by up to this
horizon_steps: 36
max_corrections: 6
