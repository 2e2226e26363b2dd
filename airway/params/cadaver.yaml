# Fresh-frozen, unperfused cadavers (Haggerty 2023, Secs. 5.2.3 and 5.2.5).
# Anatomy comes from the population sampler (population.yaml). The tissue is
# drawn per specimen: value = median * exp(log_sd * N(0, 1)).
# What the dissertation says, qualitatively [D]: the pharynx collapses against
# the device (mannequins are wide open); epiglottis, arytenoids and cords are
# far more flexible and vary in size, shape and stiffness; tissue drains and
# the tongue flattens with repeated attempts; rigor limits head and neck
# mobility; head specimens cut at C4-C7 lose laryngeal constraints.
cadaver_set:
  base:
    friction: 0.12                 # wet mucosa on a polymer film [U]; reference 1.3 suggests sweeping 0.05-0.6
    friction_rise_per_attempt: 0.0
    lubricate_every: 0
    lumen_open_fraction: 0.1
    tongue_stiffness_n_per_m: 120.0
    tongue_preload_n: 1.0
    epiglottis_modulus_mpa: 1.0
    epiglottis_width_cm: 1.5
    epiglottis_rest_deg: 30.0
    larynx_stiffness_n_per_m: 800.0
    arytenoid_stiffness_n_per_m: 300.0
    cord_gap_cm: 0.8
    cord_stiffness_n_per_m: 200.0
    esophagus_open_cm: 0.3         # collapsed
    neck_mobility: 0.3
    drain_per_attempt: 0.08        # tongue flattens as it drains [U]
    contact_stiffness_n_per_m: 2.0e4
  # Tongue: E ~ 3 G ~ 8 kPa (MR elastography, J Biomech 2011;44:450) over the
  # ~2 x 3 cm patch a device presses and ~4 cm of depth gives k ~ E A / h ~ 120 N/m [C].
  tongue_stiffness_n_per_m: {median: 120.0, log_sd: 0.4}
  # Supine, the ~80 g tongue (66.7-83.1 cm3, CT) rests back on the PPW [C];
  # passive closing pressure near or above 0 (Isono 1997) means the lumen is closed.
  # The median is for the reference tongue, 83.1 cm3 (88 g at 1.06 g/cm3: 0.86 N of
  # weight); sample_cadaver scales each draw by the specimen's V / 83.1 cm3, its weight
  # [U: the preload taken proportional to the tongue's weight].
  tongue_preload_n: {median: 0.8, log_sd: 0.5}
  tongue_preload_per_bmi: 0.03     # [U] obesity narrows the oropharynx (Eur Arch ORL 2009;266:559)
  # Obesity raises passive pharyngeal collapsibility: Pcrit correlates with an obesity
  # factor (r = 0.47, 34 men) and the oro-pharyngeal junction's area falls with BMI
  # (Eur Arch ORL 2009;266:559) [V direction]. The rest opening is multiplied by
  # exp(-0.03 (BMI - 25)): 0.64 at BMI 40 [U size].
  lumen_open_per_bmi: 0.03
  # Elastic cartilage: no direct modulus found; swept over more than a decade
  # (airway-data 1.3) and far below the mannequins' silicone [D].
  epiglottis_modulus_mpa: {median: 1.0, log_sd: 0.9}
  epiglottis_rest_deg: {median: 30.0, log_sd: 0.35}   # leans back, often onto the PPW, when collapsed [U]
  lumen_open_fraction: {median: 0.1, log_sd: 0.6}
  larynx_stiffness_n_per_m: {median: 800.0, log_sd: 0.4}
  arytenoid_stiffness_n_per_m: {median: 300.0, log_sd: 0.5}
  cord_gap_cm: {median: 0.8, log_sd: 0.3}
  # Table 5.2's specimen types and what their cuts remove. Neck mobility (0 locked,
  # 1 free) is drawn per specimen from a Beta: rigor limits head and neck mobility
  # (Sec. 5.2.5) [D], to a degree that varies with the time since death and the
  # thaw; a bust's cut near the nipple line frees it a little, a head's cut at C4-C7
  # more [D direction]. Means and SDs [U]: fresh-frozen full bodies stiff (mean 0.3,
  # SD 0.12: 90 % between about 0.12 and 0.52).
  specimen_types:
    full_body: {larynx_support_factor: 1.0, neck_mobility: {mean: 0.3, sd: 0.12}}
    bust: {larynx_support_factor: 0.85, neck_mobility: {mean: 0.35, sd: 0.12}}
    head: {larynx_support_factor: 0.4, neck_mobility: {mean: 0.5, sd: 0.15}}   # the larynx floats
