# Parameters of the `arm-plant` study (Haggerty 2023, Ch. 4). The arms
# themselves are in plants/arm/arms.yaml (robot1, robot2); a new arm is another
# entry there (or in your own arms_file) and its name here.
arms_file: null                  # null: plants/arm/arms.yaml
arms: [robot1, robot2]           # step training on the first, the Gaussian-sum example on the last
markers:                         # arms not listed: a backbone marker every third segment
  robot1: {layout: backbone, count: 4, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
  robot2: {layout: muscles, count: 5, rate_hz: 60.0, noise_mm: 0.5, latency_samples: 0}
settle_s: 4.0                    # hold for steady poses
static_map_points: 11            # differential inputs from -1 to 1 (each arm's first antagonist pair)
step_duration_s: 2.0
step_rate_hz: 500.0              # recording rate of the step responses
training:                        # Sec. 4.3.5: ~50 steps in 5 minutes at 60 Hz
  steps: 50
  hold_s: 6.0
  settle_s: 1.0
  rate_hz: 60.0
  co_contraction: complementary
gaussian_s: 20.0                 # length of the Gaussian-sum example (Sec. 4.2.5)
recording_s: 3.0                 # Meshcat replay of the start of a training run
flow_pair_duty_range: [0.3, 0.85]  # Sec. 4.2.4: the flow valves' active region (first arm's second map)
grid_arms: [robot2]              # steady bend over every input combination (the text's "nearly 180 deg")
grid_levels: 3                   # duty levels per muscle: 3^3 = 27 inputs for Robot 2 (quick: 2)
penetration_s: 30.0              # held random steps (training.hold_s each) for the self-overlap
