# Numbers stated in D. A. Haggerty, "Design, Modeling, and Control of Soft
# Robots" (dissertation, 2023), keyed by study and metric key. They fill the
# "dissertation" column of the reports and never enter a computation.

vine-environment:
  capstan_mu_15g: {paper: 0.222, source: "Sec. 2.4.1"}
  capstan_mu_20g: {paper: 0.245, source: "Sec. 2.4.1"}
  capstan_mu_mean: {paper: 0.234, source: "Sec. 2.4.1"}
  tail_tension_0g_n: {paper: 0.0824, source: "Sec. 2.4.1"}
  axial_pcr_25cm_kpa: {paper: 27.689, source: "Table 2.2, measured mean"}
  axial_pcr_printed_25cm_kpa: {paper: 29.418, source: "Table 2.2, predicted"}
  scale_lowest_pressure_diameter_cm: {paper: 2.4, source: "Sec. 2.5.2"}
  scale_4p86_bursts_at_first_buckle: {paper: true, source: "Sec. 2.5.2, Fig. 2.9"}
  scale_fraction_of_burst_1p62_2p4: {paper: [0.65, 0.65], source: "Sec. 2.5.2 (~65 %)"}
  inverted_tail_burst_revolutions: {paper: 3, source: "Sec. 2.5.3"}
  rolled_tail_max_revolutions: {paper: 6, source: "Sec. 2.5.3"}
  compliance_peak_pressure_ratio: {paper: 7, source: "Sec. 2.5.1 (nearly 7)"}
