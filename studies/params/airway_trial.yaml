# Study airway-trial: Sec. 5.2.6's head-to-head cadaver trial, replicated.
replicates: 400
max_attempts: 3          # attempts counted for overall success
alpha: 0.05
scale_factors: [1, 4, 8, 12, 16]   # copies of the 16-cadaver, 8-provider design
scale_replicates: 40
