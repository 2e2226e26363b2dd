"""Does each sampled anatomy field act on the Drake attempt? One field moved at a time.

``field_effects(seed)`` takes a median subject of the population
(``sample_population``), moves one anatomy field alone from the population's
5th to its 95th percentile, and at each end builds a full-body cadaver with
the same tissue draw (``sample_cadaver(..., anatomy=...)`` from one seed) and
runs, with one placement seed, the Drake attempts of ``PROBES``: design 1,
design 2, and design 1 with the neck free (mobility 1, the top level of the
sweep's ``neck_mobility``): in a full body's stiff neck design 1 stalls at the
turn into the pharynx, so that probe alone never meets the anatomy below the
turn (epiglottis, inlet, larynx). The field acts when some quantity read off
those simulations (``QUANTITIES``: contact forces, tilt and lift angles, seat
depth, peak pressure, times) changes by at least ``EFFECT_THRESHOLD`` between
the ends.

The relative change of a quantity is ``|x95 - x5| / max(|x5|, |x95|)``; it
is 0 when the change is below the quantity's resolution (so two zeros, or
two values that differ by solver noise, count as no change) and NaN when
either end is NaN (the quantity was not measured, e.g. design 2's lift in a
design-1 attempt); NaNs are never counted as an effect.

An end at which the median subject with the moved field cannot be laid out
(a validation error of the anatomy or its geometry) is moved toward the
median one percentile at a time until it can; the error and the percentile
used are kept in the ``FieldEffect``.

Sex, height and age act through the sampler only (they set the drawn
dimensions, not the plant), so they are not moved here.
"""

import dataclasses as dc

import numpy as np

from airway.anatomy import DRAWN, Anatomy, load_population, sample_population
from airway.attempt import condition, provider
from airway.batches import AttemptJob, run_job, seed_for
from airway.device import load_devices, make_device
from airway.geometry import airway_geometry
from airway.sizing import nearest_size
from airway.tissue import load_cadaver_set, sample_cadaver
from plants.common.parallel import process_map

FIELDS = (*DRAWN, "bmi")
EFFECT_THRESHOLD = 0.05
# Outcome columns read off the simulation, and the change (in their units) below
# which two readings count as equal: the solver's repeatability, not a physical size.
QUANTITIES = {
    "peak_tissue_force_n": 0.01,
    "epiglottis_tilt_deg": 0.1,
    "design2_lift_deg": 0.1,
    "design2_seat_depth_cm": 0.01,
    "design2_tool_force_n": 0.01,
    "peak_pressure_kpa": 0.1,
    "growth_time_s": 0.01,
    "time_to_intubate_s": 0.01,
}
# probe -> (design, neck mobility override or None: the specimen's own)
PROBES = {"design1": ("design1", None), "design2": ("design2", None),
          "design1_free_neck": ("design1", 1.0)}
POPULATION_DRAWS = 4000
PERCENTILES = (5.0, 95.0)


@dc.dataclass
class FieldEffect:
    """What moving one anatomy field from its low to its high end did.

    Attributes:
        field: the ``Anatomy`` field moved.
        low, high: its values at the two ends (the field's unit).
        low_percentile, high_percentile: the population percentiles used (5
            and 95 unless an end could not be laid out).
        changes: ``"probe/quantity"`` -> relative change (NaN: not measured).
        modes: probe -> (failure mode at the low end, at the high end).
        error: the validation error met at the 5th or 95th percentile, "" if none.
    """

    field: str
    low: float
    high: float
    low_percentile: float
    high_percentile: float
    changes: dict
    modes: dict
    error: str = ""

    @property
    def largest(self) -> tuple[str, float]:
        """(``"probe/quantity"``, relative change) of the largest measured change."""
        finite = {k: v for k, v in self.changes.items() if np.isfinite(v)}
        if not finite:
            return "", float("nan")
        key = max(finite, key=finite.get)
        return key, float(finite[key])

    @property
    def has_effect(self) -> bool:
        change = self.largest[1]
        return bool(np.isfinite(change) and change >= EFFECT_THRESHOLD)


def relative_change(x0: float, x1: float, resolution: float) -> float:
    """``|x1 - x0| / max(|x0|, |x1|)``; 0 below ``resolution``, NaN if either is NaN."""
    x0, x1 = float(x0), float(x1)
    if not (np.isfinite(x0) and np.isfinite(x1)):
        return float("nan")
    if abs(x1 - x0) < resolution:
        return 0.0
    return abs(x1 - x0) / max(abs(x0), abs(x1))


def median_subject(population: list[Anatomy]) -> Anatomy:
    """Every numeric field at its population median (sex male: it drives no mechanics)."""
    numeric = [f.name for f in dc.fields(Anatomy) if f.name not in ("name", "sex")]
    return Anatomy(name="median", sex="male",
                   **{k: float(np.median([getattr(a, k) for a in population])) for k in numeric})


def _specimen(anatomy: Anatomy, seed, cadavers):
    """The full-body cadaver of ``anatomy`` (tissue from ``seed``), laid out or ValueError."""
    specimen = sample_cadaver(np.random.default_rng(seed), "full_body", cadavers,
                              anatomy=anatomy, name=anatomy.name)
    airway_geometry(specimen.anatomy, specimen.tissue)
    return specimen


def _end(field, values, percentile, median, seed, cadavers):
    """(specimen, percentile used, error) at one end, stepping toward the median if needed."""
    errors = []
    step = 1.0 if percentile < 50.0 else -1.0
    while (50.0 - percentile) * step > 0:
        value = float(np.percentile(values, percentile))
        anatomy = dc.replace(median, name=f"{field}@p{percentile:g}", **{field: value})
        try:
            return _specimen(anatomy, seed, cadavers), percentile, (errors or [""])[0]
        except ValueError as err:
            errors.append(f"p{percentile:g} ({field} = {value:.4g}): {err}")
        percentile += step
    raise ValueError(f"{field}: no percentile between {percentile:g} and 50 lays out with the "
                     f"median subject: {errors[0]}")


def field_jobs(seed: int, fields=None, draws: int = POPULATION_DRAWS,
               who: str = "expert") -> tuple[list[AttemptJob], list[dict]]:
    """The attempts of ``field_effects`` and, per field, its ends (plain data).

    Args:
        seed: drives the population draws, the tissue draw and the placement.
        fields: the fields to move (default ``FIELDS``).
        draws: population size the percentiles are taken from.
        who: the provider placing the devices.

    Returns:
        (jobs, ends): one job per field, end (low, high) and probe
        (``PROBES``), labelled ``field``, ``end`` and ``probe``; and one dict per field
        with ``field``, ``low``, ``high``, ``low_percentile``,
        ``high_percentile`` and ``error``.
    """
    fields = FIELDS if fields is None else tuple(fields)
    unknown = sorted(set(fields) - set(FIELDS))
    if unknown:
        raise ValueError(f"fields must be among {FIELDS}, got {unknown}")
    priors = load_population()
    cadavers = load_cadaver_set()
    devices = load_devices()
    population = sample_population(np.random.default_rng(seed_for(seed, 0)), draws, priors)
    median = median_subject(population)
    # One design-1 size for every end: the size for the median's ITG (sizing by
    # external measures sees none of the hidden fields).
    size = nearest_size(devices.design1.sizes, median.itg_cm)
    who_, where = provider(who), condition("clean")
    tissue_seed, placement_seed = seed_for(seed, 1), seed_for(seed, 2)
    jobs, ends = [], []
    for field in fields:
        values = np.array([getattr(a, field) for a in population])
        low, p_low, e_low = _end(field, values, PERCENTILES[0], median, tissue_seed, cadavers)
        high, p_high, e_high = _end(field, values, PERCENTILES[1], median, tissue_seed,
                                    cadavers)
        ends.append(dict(field=field, low=getattr(low.anatomy, field),
                         high=getattr(high.anatomy, field), low_percentile=p_low,
                         high_percentile=p_high,
                         error="; ".join(e for e in (e_low, e_high) if e)))
        for end, specimen in (("low", low), ("high", high)):
            for probe, (design, neck) in PROBES.items():
                device = make_device(design, size if design == "design1" else None, devices)
                if neck is not None:
                    specimen = dc.replace(specimen, tissue=dc.replace(specimen.tissue,
                                                                      neck_mobility=neck))
                jobs.append(AttemptJob(specimen, device, who_, where, placement_seed, "drake",
                                       dict(field=field, end=end, probe=probe)))
    return jobs, ends


def effects_from_rows(ends: list[dict], rows: list[dict]) -> list[FieldEffect]:
    """The ``FieldEffect`` of each field from its ends and the rows of ``field_jobs``."""
    by = {(r["field"], r["end"], r["probe"]): r for r in rows}
    out = []
    for end in ends:
        field = end["field"]
        changes, modes = {}, {}
        for probe in PROBES:
            lo, hi = by[(field, "low", probe)], by[(field, "high", probe)]
            modes[probe] = (lo["failure_mode"], hi["failure_mode"])
            for key, resolution in QUANTITIES.items():
                changes[f"{probe}/{key}"] = relative_change(lo[key], hi[key], resolution)
        out.append(FieldEffect(changes=changes, modes=modes, **end))
    return out


def field_effects(seed: int = 0, fields=None, draws: int = POPULATION_DRAWS,
                  who: str = "expert", workers: int | None = None) -> list[FieldEffect]:
    """Each field of ``fields`` (default ``FIELDS``) moved alone, 5th to 95th percentile.

    Runs six Drake attempts per field (two ends x three probes) in worker
    processes (``process_map``); see the module's docstring for what is
    compared. Same ``seed``, same result.
    """
    jobs, ends = field_jobs(seed, fields, draws, who)
    rows = process_map(run_job, jobs, "anatomy effects", "attempt", workers)
    return effects_from_rows(ends, rows)
