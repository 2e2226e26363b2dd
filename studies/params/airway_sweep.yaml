# Study airway-sweep: first-pass success maps with the closed-form surrogate, on Dask.
attempts_per_cell: 300
subgroup_attempts_per_cell: 75   # x 32 cells of the 2^5 design: 2400 attempts
setting_attempts: 2000
workers: null            # LocalCluster processes: one per core
scheduler: null          # or "tcp://host:8786" for an existing cluster
settings:                # the provider and airway that stand for each setting of eq. 5.1 [U]
  or: [expert, clean]
  in_hospital: [expert, soiled]
  out_of_hospital: [novice, soiled]
resume_attempts: 2000
# Drake attempts (not the surrogate): the 2^5 subgroup design, 32 cells x 13 =
# 416 attempts, for odds ratios from the simulated mechanics; design 1 against
# collapse and neck mobility, every level on the same specimens and placements.
drake_subgroup_attempts: 13
drake_trend_attempts: 15
# The surrogate scored out of sample: Drake attempts per success map (ceil(60 / cells) per
# cell: 81 + 60 + 60 + 64 + 60 = 325 over the five maps), seeded apart from every tuning
# attempt (airway/validation.py); airway-attempt runs the same sweeps, so one run serves both.
heldout_attempts_per_map: 60
