# Arm scenarios (plants.arm.station.ArmScenario): one named set per arm experiment.
# The training seeds are the arm-control study's for its seed 0, so a scenario
# reuses that study's cached episodes.
robot1: &robot1
  arm: robot1
  markers: {layout: backbone, count: 4, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  rate_hz: 60.0
  training: {steps: 30, hold_s: 10.0, settle_s: 1.0, co_contraction: complementary,
             levels: duty, hold: settle, settle_speed_mps: 0.01}
  training_seeds: [1369798745, 2153889110]
  # The dissertation's controller (Sec. 4.3.5).
  controller: {delays: 2, training_minutes: 5.0, q_tip: 1.0, q_other: 1.0, r: 3.0,
               reference: tiled}
  seed: 0
robot1_ball:
  <<: *robot1
  ball: {mass_g: 3.7, diameter_cm: 4.0, capture_radius_cm: 3.0, hold_stiffness_n_per_m: 300.0,
         hold_damping_ratio: 0.7, string_length_cm: 60.0, string_stiffness_n_per_m: 300.0,
         string_damping_ratio: 0.3, contact_stiffness_n_per_m: 400.0,
         contact_dissipation_s_per_m: 5.0, friction: 0.5}
  pivot_m: [0.12, 0.0, 0.17]        # the string hangs the ball about 0.12 m off the axis
robot2:
  arm: robot2
  markers: {layout: muscles, count: 5, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  rate_hz: 60.0
  training: {steps: 30, hold_s: 10.0, settle_s: 1.0, co_contraction: complementary,
             levels: duty, hold: settle, settle_speed_mps: 0.01}
  training_seeds: [3408867410]
  controller: {delays: 2, training_minutes: 5.0, q_tip: 1.0, q_other: 1.0, r: 3.0,
               reference: tiled}
  seed: 0
