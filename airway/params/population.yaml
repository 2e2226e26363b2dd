# Priors of the adult population sampled by airway.anatomy (Haggerty 2023, Ch. 5).
# Every entry names its source, copied from the project's airway literature notes
# (sections 1.1-1.3), tagged [V] (value read in the named source, usually its
# abstract) or [U] (assumed or inferred; a hypothesis to sweep).
#
# Anatomy quantity x of a subject of sex s (male/female):
#   x = s_mean + height.coef * (H - Hbar_s) + bmi.coef * (BMI - bmi.ref)
#       + age.coef * (age - age.ref) [only above age.ref if age.hinge]
#       + offset.value + Normal(0, s_sd),
# where Hbar_s is the sex's mean height below; every draw (demographics
# included) is redrawn until it lies in airway.anatomy.ANATOMY_RANGES.

demographics:
  p_male:
    value: 0.5
    source: "[U] assumed: equal numbers of men and women."
  height_cm:                        # Normal per sex
    male_mean: 175.4
    female_mean: 161.7
    male_sd: 7.6
    female_sd: 7.1
    source: >-
      [U] US adults 20+, NHANES 2015-2018 (Fryar CD et al., Anthropometric reference
      data for children and adults: United States, 2015-2018, Natl Health Stat Report
      2021;160): means 175.4 cm (M), 161.7 cm (F) as quoted, not re-read here; SDs
      7.6 / 7.1 cm assumed.
  bmi:                              # lognormal with this mean and SD
    mean: 29.6
    sd: 6.9
    source: >-
      [U] US adults, NHANES 2015-2018 (Fryar CD et al., Natl Health Stat Report
      2021;160): mean about 29.6, SD about 6.9 kg/m^2 as quoted; lognormal shape
      and sex-independence assumed.
  age_y:                            # uniform
    low: 18.0
    high: 85.0
    source: "[U] assumed: adults 18-85 y, uniform (no age structure of intubated patients)."

anatomy:
  itg_cm:
    male_mean: 12.5
    female_mean: 11.25
    male_sd: 1.1                    # residual SD given sex, height, BMI and age
    female_sd: 1.1
    source: >-
      [U] the "defensible prior" of the notes (sec. 1.1) derived from incisor-cricoid
      13.9 +- 1.9 cm (Lee SK, Yoo CW, Korean J Crit Care Med 1997;12:143 [V]),
      canine-vocal cords 9.79 +- 1.27 cm (Techanivate A et al., J Med Assoc Thai 2005
      [V]) and mouth-carina minus vocal cords-carina (Varshney M et al., Indian J
      Anaesth 2011;55:488 [V]): mu 12.5 (M) / 11.25 (F) cm, sigma_res 1.1 cm
      (range 1.0-1.3).
    height:
      coef: 0.06
      source: >-
        [U] 0.06 cm per cm of height, inside the notes' 0.03-0.10 (whole-airway length
        slopes 0.056-0.20 cm/cm: Cherng C-H et al., J Clin Anesth 2002;14:271; Gomez JC
        et al., Rev Colomb Anestesiol 2016;44:228 [V]; ITG is about half the airway).
    bmi:
      coef: 0.02
      ref: 27.0
      source: >-
        [U] 0.02 cm per BMI unit above 27: weight gain lengthens the upper airway
        (tongue fat, lower hyoid), Respir Res 2020 (s12931-020-01532-8) [V direction,
        U size].
    age:
      coef: 0.01
      ref: 40.0
      hinge: true
      source: >-
        [U] 0.01 cm per year over 40: the larynx descends with age, notably after the
        40s (Ishibashi 2019, Nihon Kikan Shokudoka Gakkai Kaiho 70:219 [V direction,
        U size]).
  oral_depth_cm:
    male_mean: 9.07
    female_mean: 8.69
    male_sd: 0.6                    # residual about the ITG term; marginal SD ~0.69 / 0.62
    female_sd: 0.5
    source: >-
      [V] lower lip to posterior pharyngeal wall at C1, Euclidean CT distance, 66
      patients: 90.7 +- 6.9 mm (M), 86.9 +- 5.9 mm (F); Surg Radiol Anat 2020;42:695
      (PMID 31858189).
    offset:
      value: -1.0
      source: "[U] assumed 1.0 cm from the lower lip back to the upper incisors."
    itg:
      coef: 0.3
      source: >-
        [U] the oral depth is the first leg of the incisor-to-glottis path, so the two
        correlate; a slope of 0.3 (correlation about 0.5) keeps the glottis at least
        2.5 cm beyond the oral depth for nearly every draw without truncating the ITG.
  pharynx_gap_cm:
    male_mean: 2.08
    female_mean: 1.65
    male_sd: 0.46
    female_sd: 0.34
    source: >-
      [V] vallecula base to posterior pharyngeal wall, CT: 20.8 +- 4.6 mm (M),
      16.5 +- 3.4 mm (F); Surg Radiol Anat 2020;42:695 (PMID 31858189).
  vallecula_depth_cm:
    male_mean: 1.0
    female_mean: 1.0
    male_sd: 0.2
    female_sd: 0.2
    # Drives the proxy's seat: the tongue base's face ends this far above the epiglottis
    # hinge (airway.geometry, a_vallecula), the pocket design 2's assembly drops into.
    source: "[U] assumed 1.0 +- 0.2 cm; no measured vallecula depth in the notes."
  epiglottis_length_cm:
    male_mean: 3.0
    female_mean: 2.7
    male_sd: 0.4
    female_sd: 0.4
    source: >-
      [U] typical adult epiglottis 25-35 mm, longer in men (length M > F: Ozeren
      Keskek C, Aytugar E, BMC Med Imaging 2024 [V direction; lengths not retrieved]).
  epiglottis_thickness_mm:
    male_mean: 2.41
    female_mean: 2.21
    male_sd: 0.22
    female_sd: 0.22
    source: >-
      [V] ultrasound, 2.31 +- 0.22 mm (M 2.41, F 2.21), r = 0.37 with BMI; Paik JH et
      al., J Korean Soc Emerg Med 2006. [U] the pooled SD 0.22 used as the residual SD.
    bmi:
      coef: 0.02
      ref: 25.0
      source: >-
        [V] +0.02 mm per BMI unit (ultrasound, 124 Chinese adults; Authorea preprint).
        [U] taken as linear about BMI 25.
  inlet_length_cm:
    male_mean: 3.0
    female_mean: 2.7
    male_sd: 0.3
    female_sd: 0.3
    source: >-
      [U] assumed: sagittal laryngeal-inlet length, epiglottis base to arytenoid top,
      3.0 (M) / 2.7 (F) +- 0.3 cm; laryngeal lengths are larger in men (Inamoto Y et
      al., J Oral Rehabil 2015 [V direction]).
  arytenoid_height_cm:
    male_mean: 0.8
    female_mean: 0.8
    male_sd: 0.15
    female_sd: 0.15
    source: "[U] assumed 0.8 +- 0.15 cm."
  trachea_diameter_cm:
    male_mean: 1.9
    female_mean: 1.55
    male_sd: 0.2
    female_sd: 0.2
    source: >-
      [U] cricoid-level (narrowest) diameter 1.9 (M) / 1.55 (F) +- 0.2 cm; females 3.5
      mm smaller at equal height, cricoid the narrowest level (Seymour AH, Prakash N,
      J Cardiothorac Vasc Anesth 2002 [V]).
  tongue_volume_cm3:                # drives the tongue body's mass, size and a cadaver's preload
    male_mean: 83.1
    female_mean: 66.7
    male_sd: 12.0
    female_sd: 12.0
    source: >-
      [V] CT of 200 patients: 83.1 cm^3 (M), 66.7 cm^3 (F), correlated with hyoid
      volume (Amasya Univ. CT study). [U] SD 12 cm^3 assumed.
    bmi:
      coef: 1.5
      ref: 25.0
      source: >-
        [U] +1.5 cm^3 per BMI unit about 25: fat infiltrates the tongue with weight
        gain (Respir Res 2020, s12931-020-01532-8 [V direction, U size]).
