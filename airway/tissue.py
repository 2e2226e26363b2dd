"""Mechanical proxy of the airway's soft tissue, and the specimens that carry it.

A ``Specimen`` is what one intubation attempt meets: an anatomy (geometry,
``airway.anatomy``), the tissue proxy's parameters (``Tissue``) and its kind
(mannequin or cadaver). Parameter sets live in ``airway/params``:
``mannequins.yaml`` (the five mannequins of Table 5.1, fixed) and
``cadaver.yaml`` (tissue distributions and the specimen types of Table 5.2,
drawn per specimen with the anatomy from the population sampler).

The tissue's history across attempts enters through ``Specimen.attempt``:
mannequin lubricant wears off between renewals; cadaver tissue drains and
flattens (Sec. 5.2.5).
"""

import dataclasses as dc
import os

import numpy as np
from pydrake.common.yaml import yaml_load_typed

from airway.anatomy import TONGUE_REF_VOLUME_CM3, Anatomy, sample_anatomy, validate_anatomy
from plants.common.validation import (
    require_friction,
    require_in_range,
    require_nonnegative,
    require_positive,
)

PARAMS_DIR = os.path.join(os.path.dirname(__file__), "params")
KINDS = ("mannequin", "cadaver")
SPECIMEN_TYPES = ("full_body", "bust", "head", "mannequin")


@dc.dataclass
class Tissue:
    """The deformable proxy of one specimen (YAML units in the names).

    Attributes:
        friction: device-tissue Coulomb friction, fresh lubricant / wet mucosa.
        friction_rise_per_attempt: rise of the friction per attempt since the
            last lubrication (silicone mannequins dry out).
        lubricate_every: attempts between lubricant renewals (0: never).
        lumen_open_fraction: rest opening of the oro- and hypopharynx as a
            fraction of the anatomy's ``pharynx_gap_cm`` (1: wide open, as in
            mannequins; near 0: collapsed against the posterior wall).
        tongue_stiffness_n_per_m: stiffness of the tongue base pushed
            anteriorly (its compliant body's spring).
        tongue_preload_n: force with which the collapsed tongue base rests on
            the posterior wall.
        epiglottis_modulus_mpa: flexural modulus of the epiglottis; with its
            thickness and width it sets the hinge stiffness 3 E I / L.
        epiglottis_width_cm: width of the epiglottis (for E I).
        epiglottis_rest_deg: posterior tilt of the epiglottis from the
            pharyngeal axis at rest.
        larynx_stiffness_n_per_m: support of the larynx (arytenoids, cricoid,
            party wall) pushed anteriorly when the esophagus is opened.
        arytenoid_stiffness_n_per_m: stiffness of the arytenoid step pushed
            down (inferiorly) by a device entering the inlet.
        cord_gap_cm: opening the vocal cords' proxy leaves at rest.
        cord_stiffness_n_per_m: stiffness of the cords pushed apart.
        esophagus_open_cm: rest opening of the esophagus.
        neck_mobility: 1 for a freely positioned head (sniffing position), 0
            for a locked neck (rigor, C-collar); sets the oral-pharyngeal turn.
        drain_per_attempt: fraction of the tongue's stiffness and preload lost
            per attempt (cadaver tissue drains without perfusion).
        contact_stiffness_n_per_m: point-contact stiffness of tissue surfaces.
    """

    friction: float = 0.3
    friction_rise_per_attempt: float = 0.0
    lubricate_every: int = 0
    lumen_open_fraction: float = 1.0
    tongue_stiffness_n_per_m: float = 2000.0
    tongue_preload_n: float = 0.0
    epiglottis_modulus_mpa: float = 20.0
    epiglottis_width_cm: float = 1.5
    epiglottis_rest_deg: float = 20.0
    larynx_stiffness_n_per_m: float = 3000.0
    arytenoid_stiffness_n_per_m: float = 3000.0
    cord_gap_cm: float = 1.4
    cord_stiffness_n_per_m: float = 2000.0
    esophagus_open_cm: float = 1.6
    neck_mobility: float = 1.0
    drain_per_attempt: float = 0.0
    contact_stiffness_n_per_m: float = 2.0e4


@dc.dataclass
class Specimen:
    """What one attempt meets.

    Attributes:
        name: e.g. ``trucorp_normal`` or ``cadaver_07``.
        kind: ``mannequin`` or ``cadaver``.
        specimen_type: ``mannequin``, or ``full_body``, ``bust``, ``head``.
        anatomy: the geometry.
        tissue: the proxy's parameters before any attempt.
        attempt: attempts already made on this specimen (0 for the first).
    """

    name: str = "specimen"
    kind: str = "mannequin"
    specimen_type: str = "mannequin"
    anatomy: Anatomy = dc.field(default_factory=Anatomy)
    tissue: Tissue = dc.field(default_factory=Tissue)
    attempt: int = 0


def validate_tissue(t: Tissue) -> None:
    """Raises ValueError naming the field for any tissue value out of range."""
    require_friction("tissue.friction", t.friction)
    require_nonnegative("tissue.friction_rise_per_attempt", t.friction_rise_per_attempt)
    if int(t.lubricate_every) != t.lubricate_every or t.lubricate_every < 0:
        raise ValueError(f"tissue.lubricate_every must be an integer >= 0, got "
                         f"{t.lubricate_every!r}")
    require_in_range("tissue.lumen_open_fraction", t.lumen_open_fraction, 0.0, 1.0,
                     closed_high=True)
    for key in ("tongue_stiffness_n_per_m", "epiglottis_modulus_mpa", "epiglottis_width_cm",
                "larynx_stiffness_n_per_m", "arytenoid_stiffness_n_per_m", "cord_gap_cm",
                "cord_stiffness_n_per_m", "esophagus_open_cm", "contact_stiffness_n_per_m"):
        require_positive(f"tissue.{key}", getattr(t, key))
    require_nonnegative("tissue.tongue_preload_n", t.tongue_preload_n)
    require_in_range("tissue.epiglottis_rest_deg", t.epiglottis_rest_deg, -30.0, 90.0)
    require_in_range("tissue.neck_mobility", t.neck_mobility, 0.0, 1.0, closed_high=True)
    require_in_range("tissue.drain_per_attempt", t.drain_per_attempt, 0.0, 0.5)


def validate_specimen(s: Specimen) -> None:
    if s.kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {s.kind!r}")
    if s.specimen_type not in SPECIMEN_TYPES:
        raise ValueError(f"specimen_type must be one of {SPECIMEN_TYPES}, got "
                         f"{s.specimen_type!r}")
    if int(s.attempt) != s.attempt or s.attempt < 0:
        raise ValueError(f"attempt must be an integer >= 0, got {s.attempt!r}")
    validate_anatomy(s.anatomy)
    validate_tissue(s.tissue)


def tissue_at_attempt(s: Specimen) -> Tissue:
    """The tissue as the attempt ``s.attempt`` finds it (lubricant, draining)."""
    t = s.tissue
    since_lube = s.attempt % t.lubricate_every if t.lubricate_every else s.attempt
    drained = (1.0 - t.drain_per_attempt) ** s.attempt
    return dc.replace(
        t,
        friction=min(t.friction + t.friction_rise_per_attempt * since_lube, 1.0),
        tongue_stiffness_n_per_m=t.tongue_stiffness_n_per_m * drained,
        tongue_preload_n=t.tongue_preload_n * drained)


# -- mannequins ----------------------------------------------------------
@dc.dataclass
class MannequinSet:
    """The mannequins of Table 5.1: name -> specimen (``anatomy`` and ``tissue``)."""

    mannequins: dict[str, Specimen] = dc.field(default_factory=dict)


def load_mannequins(path: str | None = None) -> dict[str, Specimen]:
    path = path or os.path.join(PARAMS_DIR, "mannequins.yaml")
    loaded = yaml_load_typed(schema=MannequinSet, filename=path, child_name="mannequin_set")
    out = {}
    for name, specimen in loaded.mannequins.items():
        specimen = dc.replace(specimen, name=name, kind="mannequin", specimen_type="mannequin")
        validate_specimen(specimen)
        out[name] = specimen
    return out


def mannequin(name: str, path: str | None = None) -> Specimen:
    """One mannequin by name; ValueError lists the known names."""
    sets = load_mannequins(path)
    if name not in sets:
        raise ValueError(f"mannequin must be one of {sorted(sets)}, got {name!r}")
    return sets[name]


# -- cadavers ------------------------------------------------------------
@dc.dataclass
class Spread:
    """A log-normal draw: median and the SD of its natural log (0: fixed)."""

    median: float = 1.0
    log_sd: float = 0.0


@dc.dataclass
class Beta:
    """A Beta draw on [0, 1] by its mean and standard deviation (0: fixed at the mean)."""

    mean: float = 0.5
    sd: float = 0.0

    def check(self, name: str) -> None:
        """Raises ValueError unless 0 < mean < 1 and 0 <= sd < sqrt(mean (1 - mean))."""
        require_in_range(f"{name}.mean", self.mean, 0.0, 1.0, open_low=True)
        limit = np.sqrt(self.mean * (1.0 - self.mean))
        if not 0.0 <= self.sd < limit:
            raise ValueError(f"{name}.sd must lie in [0, {limit:.3g}) for mean {self.mean:g}, "
                             f"got {self.sd!r}")

    def draw(self, rng: np.random.Generator) -> float:
        if self.sd == 0.0:
            return float(self.mean)
        total = self.mean * (1.0 - self.mean) / self.sd**2 - 1.0  # a + b
        return float(rng.beta(self.mean * total, (1.0 - self.mean) * total))


@dc.dataclass
class SpecimenType:
    """What a cut does (Sec. 5.2.5): the larynx loses support; the neck frees.

    ``neck_mobility`` is drawn per specimen (rigor locks some necks more than others).
    """

    larynx_support_factor: float = 1.0
    neck_mobility: Beta = dc.field(default_factory=lambda: Beta(mean=0.3))


@dc.dataclass
class CadaverSet:
    """Tissue distributions of fresh-frozen cadavers (each entry with its source).

    ``tongue_preload_per_bmi`` and ``lumen_open_per_bmi`` (per BMI unit above 25)
    carry the obesity of the specimen's anatomy into its collapse
    (``sample_cadaver``); ``specimen_types`` the cuts and the necks' mobility.
    """

    base: Tissue = dc.field(default_factory=Tissue)
    tongue_stiffness_n_per_m: Spread = dc.field(default_factory=Spread)
    tongue_preload_n: Spread = dc.field(default_factory=Spread)
    epiglottis_modulus_mpa: Spread = dc.field(default_factory=Spread)
    epiglottis_rest_deg: Spread = dc.field(default_factory=Spread)
    lumen_open_fraction: Spread = dc.field(default_factory=Spread)
    larynx_stiffness_n_per_m: Spread = dc.field(default_factory=Spread)
    arytenoid_stiffness_n_per_m: Spread = dc.field(default_factory=Spread)
    cord_gap_cm: Spread = dc.field(default_factory=Spread)
    tongue_preload_per_bmi: float = 0.0
    lumen_open_per_bmi: float = 0.0
    specimen_types: dict[str, SpecimenType] = dc.field(default_factory=dict)


_SPREAD_FIELDS = ("tongue_stiffness_n_per_m", "tongue_preload_n", "epiglottis_modulus_mpa",
                  "epiglottis_rest_deg", "lumen_open_fraction", "larynx_stiffness_n_per_m",
                  "arytenoid_stiffness_n_per_m", "cord_gap_cm")


def load_cadaver_set(path: str | None = None) -> CadaverSet:
    path = path or os.path.join(PARAMS_DIR, "cadaver.yaml")
    loaded = yaml_load_typed(schema=CadaverSet, filename=path, child_name="cadaver_set")
    for key in _SPREAD_FIELDS:
        spread = getattr(loaded, key)
        require_positive(f"{key}.median", spread.median)
        require_nonnegative(f"{key}.log_sd", spread.log_sd)
    for name, kind in loaded.specimen_types.items():
        kind.neck_mobility.check(f"specimen_types.{name}.neck_mobility")
    validate_tissue(loaded.base)
    return loaded


def sample_cadaver(rng: np.random.Generator, specimen_type: str = "full_body",
                   cadavers: CadaverSet | None = None, anatomy: Anatomy | None = None,
                   name: str = "cadaver", priors=None) -> Specimen:
    """A cadaver: anatomy from the population ``priors`` (unless given) and tissue from
    ``cadavers``; pass both when drawing many.

    The anatomy acts on the tissue drawn for it: the collapsed tongue's preload,
    its weight on the posterior wall supine, scales with its volume (relative to
    ``TONGUE_REF_VOLUME_CM3``, for which ``tongue_preload_n`` is set) and rises
    with BMI (``tongue_preload_per_bmi``, per unit above 25); the rest opening
    shrinks with BMI (``exp(-lumen_open_per_bmi (BMI - 25))``). With the same
    ``rng`` state, another anatomy gives the same underlying draws. The neck's
    mobility is drawn last, from the specimen type's Beta.
    """
    cadavers = cadavers or load_cadaver_set()
    if specimen_type not in cadavers.specimen_types:
        raise ValueError(f"specimen_type must be one of {sorted(cadavers.specimen_types)}, "
                         f"got {specimen_type!r}")
    anatomy = anatomy if anatomy is not None else sample_anatomy(rng, priors, name=name)
    values = {}
    for key in _SPREAD_FIELDS:
        spread = getattr(cadavers, key)
        values[key] = float(spread.median * np.exp(spread.log_sd * rng.standard_normal()))
    obese = anatomy.bmi - 25.0
    values["lumen_open_fraction"] = min(
        values["lumen_open_fraction"] * np.exp(-cadavers.lumen_open_per_bmi * obese), 1.0)
    values["epiglottis_rest_deg"] = min(values["epiglottis_rest_deg"], 85.0)
    values["tongue_preload_n"] *= (anatomy.tongue_volume_cm3 / TONGUE_REF_VOLUME_CM3
                                   * (1.0 + cadavers.tongue_preload_per_bmi * obese))
    cut = cadavers.specimen_types[specimen_type]
    values["larynx_stiffness_n_per_m"] *= cut.larynx_support_factor
    values["arytenoid_stiffness_n_per_m"] *= cut.larynx_support_factor
    values["neck_mobility"] = cut.neck_mobility.draw(rng)  # last: the draws above keep theirs
    tissue = dc.replace(cadavers.base, **values)
    specimen = Specimen(name=name, kind="cadaver", specimen_type=specimen_type,
                        anatomy=anatomy, tissue=tissue)
    validate_specimen(specimen)
    return specimen
