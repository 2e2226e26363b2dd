# Parameters of the `catch-throw` study (Haggerty 2023, Sec. 4.3.3, Figs. 4.11-4.12, Movie S3).
# Robot 1 and its Koopman-LQR design (plants.arm.station.ArmScenario): the
# dissertation's controller on the arm-control study's training (same seeds, so
# the episodes come from the same cache).
scenario:
  arm: robot1
  markers: {layout: backbone, count: 4, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  rate_hz: 60.0
  training: {steps: 30, hold_s: 10.0, settle_s: 1.0, co_contraction: complementary,
             levels: duty, hold: settle, settle_speed_mps: 0.01}
  training_seeds: [1369798745, 2153889110]
  controller: {delays: 2, training_minutes: 5.0, q_tip: 1.0, q_other: 1.0, r: 3.0,
               reference: tiled}
ball: {mass_g: 3.7, diameter_cm: 4.0, capture_radius_cm: 3.0, hold_stiffness_n_per_m: 300.0,
       hold_damping_ratio: 0.7, string_length_cm: 60.0, string_stiffness_n_per_m: 300.0,
       string_damping_ratio: 0.3, contact_stiffness_n_per_m: 400.0,
       contact_dissipation_s_per_m: 5.0, friction: 0.5}
# Catch (Fig. 4.11, Movie S3: "the soft arm stays in the neutral position while the ball is
# outside the workspace ... once visible, [it] rapidly responds"). The catcher is not told the
# pivot: it estimates the swing from noisy ball positions over a window while the ball is in view.
catch_annulus: [0.3, 0.9]      # lowest point uniform over this annulus (fractions of reach_radius_m)
catch_lift_m: [0.0, 0.04]      # ... and this far above the reachable surface there (uniform)
catch_trials: 10               # swings per direction; each also run by the static-hold baseline
swing_deg: [32.0, 42.0]        # amplitude range; let go from rest at the outer turning point
ball_noise_mm: 0.5             # tracking noise of each observed ball position
window_s: 0.3                  # observations in view before the swing is estimated
refits: 2                      # estimated again on the grown window after each further window,
                               # while the arm still waits at the neutral pose (per window:
                               # a contact empties it and the count starts over)
lead_s: 0.4                    # the arm's time to reach the intercept
span_s: 0.3                    # of the reachable points this soon after the first, the nearest
                               # the axis is the intercept (the tip tracks best there)
visible_radius_m: 0.3          # the ball is seen within this distance of the axis
hold_s: 1.0                    # a catch holds the ball within the capture radius this long
catch_s: 3.5                   # the longest a swing is run: a catch on the return pass, about
                               # 2 s in, still has the whole hold time
reach_radius_m: 0.22           # the tip's reachable surface: up to this radius...
reach_tolerance_m: 0.01        # ... and this close to the bowl height
# Throw (Fig. 4.12): plan on the Koopman model, track the plan with Koopman-LQR (each first plan
# is also run open loop, the baseline), correct the aim by the miss. The four bins
# are fixed here before any run (issue 20): 0.30 and 0.45 m from the axis along +x and along -y.
bins: [[0.30, 0.0], [0.45, 0.0], [0.0, -0.30], [0.0, -0.45]]   # bin centres (x, y), m
bin_height_m: -1.0                 # rim height (the mount is at z = 0)
bin_radius_m: 0.05
throw_trials: 2                    # per bin (marker noise seeds differ), tracked
# Retraining on throw-like data: fast smooth random inputs (the Gaussian sums of Sec. 4.2.5 over
# a short record, so each bump lasts 0.2-1 s, like a throw's swing) added to the training.
retrain_trials: 1                  # per bin, the first plan made on the retrained model, tracked
                                   # by its own Koopman-LQR (and run open loop)
retrain_seeds: [301, 302]
retrain_duration_s: 20.0
retrain_gaussians: 50
throw_replays: 4                   # bins whose first throw is replayed in Meshcat
horizon_steps: 36
max_corrections: 3
