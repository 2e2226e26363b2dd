# Study airway-attempt (Haggerty 2023, Ch. 5): sizes, mannequin and cadaver first passes.
# The airway, tissue, device and provider sets are the package's own files in airway/params.
attempts_per_mannequin: 20          # Table 5.1
mannequin_provider: expert          # the developers ran the mannequin and cadaver tests
cadaver_provider: expert
specimens: {full_body: 22, bust: 3, head: 6}   # Table 5.2 by its dated rows (printed 18)
design2_specimens: 300              # design 2's rate: a new draw in that mix
heldout_attempts_per_map: 60        # the surrogate scored out of sample (as airway-sweep's)
effect_fields: []                   # anatomy moved field by field in Drake: [] is every field
window_half_cm: 1.5                 # Sec. 5.2.2
coverage_target: 0.997              # 3 sigma, Sec. 5.2.2
itg_draws: 200000
spread_factors: [0.6, 0.8, 1.0, 1.2, 1.4, 1.6]
window_sweep_cm: [-2.5, 2.0, 0.25]
fast_bench_attempts: 5000
record: true
