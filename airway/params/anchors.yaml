# Traditional-intubation anchors (first-pass success) and eq. 5.1's weights, with sources
# (as collected in the project's literature notes; [V] read in the source, [U] inferred).
weights:                 # eq. 5.1 (Haggerty 2023, Sec. 5.2.1): share of intubations by setting
  or: 0.88
  in_hospital: 0.08
  out_of_hospital: 0.04
target_first_pass:       # eq. 5.1's first-pass success by setting
  or: 0.95
  in_hospital: 0.85
  out_of_hospital: 0.65
traditional:             # first-pass success of traditional intubation
  or: {value: 0.95, source: "[D] OR difficult airway ~3 % (Sec. 5.2.1); Moon TS et al., J Anesth 2019 [V]"}
  ed: {value: 0.83, source: "[V] NEAR III, Brown CA 3rd et al., Ann Emerg Med 2015;65:363"}
  ed_video: {value: 0.851, source: "[V] DEVICE trial, Prekker ME et al., NEJM 2023;389:418 (600/705)"}
  ed_direct: {value: 0.708, source: "[V] DEVICE trial, Prekker ME et al., NEJM 2023;389:418 (504/712)"}
  prehospital: {value: 0.65, source: "[D] ~35 % prehospital failure (Sec. 5.2.1); PART initial ETI 51.6 % (Wang HE et al., JAMA 2018) [V]"}
# The trial's traditional arm (airway-trial): first-pass success by provider and airway, a
# statistical model from the anchors above, not a simulation [U]:
#   anesthesiologist, clean: the OR anchor; soiled + C-collar: the ED anchor;
#   paramedic, clean: the video-laryngoscopy-in-ED anchor less 10 pp for novices [U];
#   paramedic, soiled: the prehospital anchor.
trial_traditional:
  expert: {clean: 0.95, soiled: 0.83}
  novice: {clean: 0.75, soiled: 0.65}
trial_traditional_time_s:          # lognormal time to intubate, traditional tools [U]
  expert: {median: 30.0, log_sd: 0.35}
  novice: {median: 44.0, log_sd: 0.45}   # STM 2025: VL by prehospital providers, mean 44 s [V]
