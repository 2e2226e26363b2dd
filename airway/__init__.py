"""Soft robotic intubation in simulation (Haggerty 2023, Ch. 5).

Modules, from the patient to the sweep:

* ``anatomy``: the adult population prior (sex, height, BMI, age -> airway
  dimensions such as the incisor-to-glottis distance, ITG), sampled or
  conditioned on the trial's subgroups.
* ``tissue``: the tissue proxy; ``Specimen``, the five mannequins of Table 5.1
  and cadavers drawn per specimen type of Table 5.2.
* ``geometry``: the sagittal layout of one airway from its anatomy and tissue.
* ``plant``: ``AddAirway``, the deformable-proxy airway in a MultibodyPlant
  (walls; tongue, epiglottis, larynx, arytenoids and cords on spring-loaded
  joints); ``AddDesign2Tools`` and ``HandDrive``, design 2's introducer and
  assembly and the provider's force-limited hand that pushes them;
  ``AddDesign2Exit`` and ``ExitPath``, the sheath's exit the snap carries.
* ``device``: design 1 and design 2 as ``plants.vine`` bodies and rigid tools,
  and the 35 kPa hand pump.
* ``attempt``: ``run_attempt``, one first pass in Drake with its outcome read
  off the final state; providers and airway conditions.
* ``fast``: the closed-form surrogate of ``run_attempt`` for large sweeps.
* ``batches``: attempts as plain data (``AttemptJob``, ``run_job``), the
  branch-window, mannequin and cadaver batches, their tallies and the
  surrogate-vs-Drake confusion matrix.
* ``sizing``: size windows tiled over the ITG distribution, and their coverage
  as the distribution widens.
* ``sweep``: success-rate sweeps over factor grids on Dask, resumable, stored
  as Parquet shards (also ``python -m airway.sweep``).
* ``sweep_check``: a sweep killed and resumed, one worker against two.
* ``analysis``: the sweeps of the success maps, subgroups and settings, the
  subgroup odds ratios and the per-setting rates.
* ``effects``: each sampled anatomy field moved alone from its population's
  5th to 95th percentile, and what that changes in Drake attempts.
* ``validation``: the surrogate scored against held-out Drake attempts of
  each success map, with Wilson bounds.
* ``stats``: binomial intervals, odds ratios, paired tests and power; the
  literature anchors.
* ``trial``: the head-to-head cadaver trial of Sec. 5.2.6, emulated, replicated
  and grown for power.

Parameters are YAML files in ``airway/params`` loaded into dataclasses.
"""

__all__ = ["analysis", "anatomy", "attempt", "batches", "device", "effects", "fast", "geometry",
           "plant", "sizing", "stats", "sweep", "sweep_check", "tissue", "trial", "validation"]
