# Parameters of the `bench` study: sizes of the timed workloads.
repeats: 5                 # best of this many timings
composite_batch: 100000    # tip positions per composite-model batch
composite_sections: 20     # path sections of the benchmark path
heatmap_points: 4000       # workspace points of the orientation heat-map entry
heatmap_orientations: 450  # tip orientations tested per point
vine_segments: [30, 100]   # pre-allocated segments of the Drake vine-plant entry
vine_sim_s: 1.0            # simulated seconds per vine-plant timing
vine_grow_kpa: 4.0         # growth pressure of that timing (vine-sim's speed test)
arm_training_s: 10.0       # simulated seconds of step training per arm timing (best of repeats)
arm_peer_moment_fraction: 0.5  # step of the plant-alone and MuJoCo timings: bend moment per
                               # joint as a share of the collapse moment
koopman_samples: 18000     # snapshot samples of the Koopman fit entry (5 minutes at 60 Hz)
koopman_states: 45         # measured coordinates (Robot 2's fifteen markers)
