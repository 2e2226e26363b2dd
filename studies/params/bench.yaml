# Parameters of the `bench` study: sizes of the timed workloads.
repeats: 5                 # best of this many timings
composite_batch: 100000    # tip positions per composite-model batch
composite_sections: 20     # path sections of the benchmark path
