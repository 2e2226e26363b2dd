"""Adult airway anatomy and a population sampler (Haggerty 2023, Ch. 5).

The priors live in ``params/population.yaml``, each with its literature source.
Demographics (sex, height, BMI, age) are drawn first; each anatomy quantity is
then Normal about its per-sex mean shifted by covariate terms, and every draw is
redrawn until it lies in ``ANATOMY_RANGES``. The oral depth is also drawn below
``itg_cm - MIN_PHARYNX_DROP_CM``, so the ITG marginal (the design variable, see
``sample_itg``) is exactly the prior's.
"""

import dataclasses as dc
from pathlib import Path

import numpy as np
from pydrake.common.yaml import yaml_load_typed

POPULATION_FILE = Path(__file__).parent / "params" / "population.yaml"
SEXES = ("male", "female")
MIN_PHARYNX_DROP_CM = 2.5  # itg_cm must exceed oral_depth_cm by this much: the glottis lies
# at least 3.5 cm below the oral axis, so the epiglottis hinge stays below the oral channel
TALL_CM, HIGH_BMI, OLD_Y = 170.2, 30.0, 50.0  # Table 5.3 classes: 5'7", BMI 30, 50 y
# Skeletal muscle, about 1.06 g/cm^3 (Mendez J, Keys A, Metabolism 1960;9:184, as recalled,
# not re-read); the tongue is mostly intrinsic muscle [U: its fat, which lowers it a
# little, is ignored].
TONGUE_DENSITY_KG_PER_M3 = 1060.0
# The reference tongue the airway proxy's layout (airway.plant) and cadaver.yaml's tongue
# preload were set for: the male CT mean, 83.1 cm^3 (population.yaml, tongue_volume_cm3).
TONGUE_REF_VOLUME_CM3 = 83.1


@dc.dataclass
class Anatomy:
    """One subject's airway, datum at the upper incisors.

    Attributes:
        name: a label.
        sex: ``male`` or ``female``.
        height_cm: standing height (cm).
        bmi: body-mass index (kg/m^2).
        age_y: age (years).
        itg_cm: incisor-to-glottis distance along the airway (cm), the design variable.
        oral_depth_cm: upper incisors to the posterior pharyngeal wall, horizontal (cm).
        pharynx_gap_cm: vallecula base to the posterior pharyngeal wall (cm).
        vallecula_depth_cm: depth of the vallecula, the pocket between tongue base and
            epiglottis (cm): the tongue base's face ends this far above the hinge.
        epiglottis_length_cm: epiglottis length, base to tip (cm).
        epiglottis_thickness_mm: epiglottis thickness at its midpoint (mm).
        inlet_length_cm: sagittal length of the laryngeal inlet, epiglottis base to
            arytenoid top (cm).
        arytenoid_height_cm: height of the arytenoid prominences (cm).
        trachea_diameter_cm: inner diameter at the cricoid, the narrowest level (cm).
        tongue_volume_cm3: tongue volume (cm^3): sets the tongue body's mass and
            size (``tongue_mass``, ``tongue_scale``) and a cadaver's tongue preload.
    """

    name: str = "subject"
    sex: str = "male"
    height_cm: float = 175.4
    bmi: float = 27.0
    age_y: float = 45.0
    itg_cm: float = 12.5
    oral_depth_cm: float = 7.9
    pharynx_gap_cm: float = 2.08
    vallecula_depth_cm: float = 1.0
    epiglottis_length_cm: float = 3.0
    epiglottis_thickness_mm: float = 2.45
    inlet_length_cm: float = 3.0
    arytenoid_height_cm: float = 0.8
    trachea_diameter_cm: float = 1.9
    tongue_volume_cm3: float = 83.1


ANATOMY_RANGES: dict[str, tuple[float, float]] = {
    "height_cm": (130.0, 215.0), "bmi": (14.0, 70.0), "age_y": (16.0, 100.0),
    "itg_cm": (7.0, 20.0), "oral_depth_cm": (4.0, 12.0), "pharynx_gap_cm": (0.5, 4.5),
    "vallecula_depth_cm": (0.3, 2.0), "epiglottis_length_cm": (1.2, 5.0),
    "epiglottis_thickness_mm": (1.0, 5.0), "inlet_length_cm": (1.5, 4.5),
    "arytenoid_height_cm": (0.3, 1.5), "trachea_diameter_cm": (1.0, 2.8),
    "tongue_volume_cm3": (30.0, 160.0),
}
DRAWN = tuple(f.name for f in dc.fields(Anatomy))[5:]  # drawn after the demographics


def tongue_mass(anatomy: Anatomy) -> float:
    """The tongue's mass (kg): its volume at the density of skeletal muscle."""
    return TONGUE_DENSITY_KG_PER_M3 * anatomy.tongue_volume_cm3 * 1e-6


def tongue_scale(anatomy: Anatomy) -> float:
    """The tongue's linear size relative to the reference tongue, (V / V_ref)^(1/3).

    A tongue of another volume has the reference's shape [U: geometric similarity].
    """
    return float((anatomy.tongue_volume_cm3 / TONGUE_REF_VOLUME_CM3) ** (1.0 / 3.0))


def validate_anatomy(anatomy: Anatomy) -> None:
    """Raises ValueError naming the field, its value and the allowed range."""
    if anatomy.sex not in SEXES:
        raise ValueError(f"sex must be one of {SEXES}, got {anatomy.sex!r}")
    for key, (low, high) in ANATOMY_RANGES.items():
        value = getattr(anatomy, key)
        if not (isinstance(value, int | float) and low <= value <= high):
            raise ValueError(f"{key} must lie in [{low:g}, {high:g}], got {value!r}")
    if not anatomy.itg_cm > anatomy.oral_depth_cm + MIN_PHARYNX_DROP_CM:
        raise ValueError(
            f"itg_cm ({anatomy.itg_cm:g}) must exceed oral_depth_cm ({anatomy.oral_depth_cm:g})"
            f" + {MIN_PHARYNX_DROP_CM:g} cm: the glottis lies beyond the turn into the pharynx")


# Priors (params/population.yaml) -------------------------------------------
def _entry(cls):
    return dc.field(default_factory=cls)


@dc.dataclass
class Constant:
    value: float = 0.0
    source: str = ""


@dc.dataclass
class Term:
    """``coef * (x - ref)``, or ``coef * max(x - ref, 0)`` if ``hinge``; for ``height``,
    x - ref is the height above the sex's mean (``ref`` unused)."""

    coef: float = 0.0
    ref: float = 0.0
    hinge: bool = False
    source: str = ""


@dc.dataclass
class SexNormal:
    """Normal per sex; for anatomy, the SDs are the residual ones about the terms."""

    male_mean: float = 0.0
    female_mean: float = 0.0
    male_sd: float = 0.0
    female_sd: float = 0.0
    source: str = ""
    height: Term = _entry(Term)
    bmi: Term = _entry(Term)
    age: Term = _entry(Term)
    offset: Constant = _entry(Constant)
    itg: Term = _entry(Term)


@dc.dataclass
class MeanSd:
    mean: float = 0.0
    sd: float = 0.0
    source: str = ""


@dc.dataclass
class Uniform:
    low: float = 0.0
    high: float = 0.0
    source: str = ""


@dc.dataclass
class Demographics:
    p_male: Constant = _entry(Constant)
    height_cm: SexNormal = _entry(SexNormal)
    bmi: MeanSd = _entry(MeanSd)  # lognormal with this mean and SD, both sexes
    age_y: Uniform = _entry(Uniform)


# One SexNormal per drawn Anatomy field, in its order.
AnatomyPriors = dc.make_dataclass("AnatomyPriors", [(k, SexNormal, _entry(SexNormal))
                                                    for k in DRAWN])


@dc.dataclass
class PopulationPriors:
    demographics: Demographics = _entry(Demographics)
    anatomy: AnatomyPriors = _entry(AnatomyPriors)


def _check(obj, key: str, path) -> None:
    """Every entry in use has a source; SDs are > 0 (so a missing entry fails)."""
    values = {f.name: getattr(obj, f.name) for f in dc.fields(obj)}
    used = any(type(v) is float and v != 0 for v in values.values())
    if "source" in values and used and not values["source"].strip():
        raise ValueError(f"{path}: {key} has no source")
    for name, value in values.items():
        if name in ("sd", "male_sd", "female_sd") and not value > 0:
            raise ValueError(f"{path}: {key}.{name} must be > 0, got {value!r}")
        if dc.is_dataclass(value):
            _check(value, f"{key}.{name}".lstrip("."), path)


def load_population(path: str | Path | None = None) -> PopulationPriors:
    """The priors in ``path`` (default: the package's ``population.yaml``), checked."""
    path = Path(path) if path is not None else POPULATION_FILE
    priors = yaml_load_typed(schema=PopulationPriors, filename=str(path))
    _check(priors, "", path)
    d = priors.demographics
    if not (0.0 <= d.p_male.value <= 1.0 and d.age_y.low < d.age_y.high):
        raise ValueError(f"{path}: need 0 <= p_male <= 1 and age_y low < high, got "
                         f"{d.p_male.value}, [{d.age_y.low}, {d.age_y.high}]")
    return priors


# Sampling (vectorised over subjects) ----------------------------------------
def _truncated(draw, n: int, low, high, name: str) -> np.ndarray:
    """``draw(index)`` for the subjects ``index``, redrawn until in ``[low, high]``."""
    low, high = np.broadcast_to(low, (n,)), np.broadcast_to(high, (n,))
    x, todo = np.empty(n), np.arange(n)
    for _ in range(10_000):
        x[todo] = draw(todo)
        todo = todo[~((x[todo] >= low[todo]) & (x[todo] <= high[todo]))]
        if todo.size == 0:
            return x
    raise RuntimeError(f"{name}: the prior puts almost no mass in its range")


def _normal(rng, male, prior: SexNormal, shift, low, high, name: str) -> np.ndarray:
    """Normal per sex about its mean + ``shift``, truncated to ``[low, high]``."""
    mean = np.where(male, prior.male_mean, prior.female_mean) + shift
    sd = np.where(male, prior.male_sd, prior.female_sd)
    return _truncated(lambda i: rng.normal(mean[i], sd[i]), male.size, low, high, name)


def _bounds(key: str, cut: float, above: bool | None, low=-np.inf, high=np.inf):
    """The range of ``key`` narrowed to [low, high] and to above/below ``cut``."""
    low, high = max(ANATOMY_RANGES[key][0], low), min(ANATOMY_RANGES[key][1], high)
    return (low, high) if above is None else (max(low, cut), high) if above else (low, cut)


def _demographics(rng, priors: PopulationPriors, n: int, sex=None, height_cm=None,
                  bmi=None, age_y=None, classes=(None, None, None)) -> dict:
    """Male mask, height, BMI and age of ``n`` subjects; given values are used as is,
    drawn ones are restricted to the classes (tall, high_bmi, old) set True/False."""
    d = priors.demographics
    if sex is not None and sex not in SEXES:
        raise ValueError(f"sex must be one of {SEXES}, got {sex!r}")
    male = rng.random(n) < d.p_male.value if sex is None else np.full(n, sex == "male")
    if height_cm is None:
        bounds = _bounds("height_cm", TALL_CM, classes[0])
        height_cm = _normal(rng, male, d.height_cm, 0.0, *bounds, "height_cm")
    if bmi is None:
        s2 = np.log1p((d.bmi.sd / d.bmi.mean) ** 2)  # lognormal with the prior's mean, SD
        mu, s = np.log(d.bmi.mean) - s2 / 2, np.sqrt(s2)
        bounds = _bounds("bmi", HIGH_BMI, classes[1])
        bmi = _truncated(lambda i: np.exp(rng.normal(mu, s, i.size)), n, *bounds, "bmi")
    if age_y is None:
        age_y = rng.uniform(*_bounds("age_y", OLD_Y, classes[2], d.age_y.low, d.age_y.high), n)
    given = {"height_cm": height_cm, "bmi": bmi, "age_y": age_y}
    return {"male": male} | {k: np.broadcast_to(np.asarray(v, float), (n,))
                             for k, v in given.items()}


def _draw(rng, priors: PopulationPriors, demographics: dict, keys=DRAWN) -> dict:
    """The demographics and the anatomy ``keys`` drawn for them."""
    out = dict(demographics)
    male, height, hp = out["male"], out["height_cm"], priors.demographics.height_cm
    for key in keys:
        prior = getattr(priors.anatomy, key)
        shift = prior.offset.value + prior.height.coef * (
            height - np.where(male, hp.male_mean, hp.female_mean))
        for term, x in ((prior.bmi, out["bmi"]), (prior.age, out["age_y"])):
            dx = x - term.ref
            shift = shift + term.coef * (np.maximum(dx, 0.0) if term.hinge else dx)
        if prior.itg.coef:  # coupled to the ITG drawn before it, about the sex's ITG mean
            itg = priors.anatomy.itg_cm
            shift = shift + prior.itg.coef * (
                out["itg_cm"] - np.where(male, itg.male_mean, itg.female_mean))
        low, high = ANATOMY_RANGES[key]
        if key == "oral_depth_cm":  # the glottis lies beyond the turn into the pharynx
            high = np.minimum(high, out["itg_cm"] - MIN_PHARYNX_DROP_CM)
        out[key] = _normal(rng, male, prior, shift, low, high, key)
    return out


def _subjects(drawn: dict, names: list[str]) -> list[Anatomy]:
    male = drawn.pop("male")
    subjects = [Anatomy(name=name, sex="male" if male[i] else "female",
                        **{k: float(v[i]) for k, v in drawn.items()})
                for i, name in enumerate(names)]
    for anatomy in subjects:
        validate_anatomy(anatomy)
    return subjects


def sample_anatomy(rng: np.random.Generator, priors: PopulationPriors | None = None, *,
                   sex: str | None = None, height_cm: float | None = None,
                   bmi: float | None = None, age_y: float | None = None,
                   name: str = "subject") -> Anatomy:
    """One subject; given demographics are used as is, the rest drawn from ``priors``
    (default ``load_population()``: pass them in loops to skip reloading)."""
    priors = load_population() if priors is None else priors
    demographics = _demographics(rng, priors, 1, sex, height_cm, bmi, age_y)
    return _subjects(_draw(rng, priors, demographics), [name])[0]


def sample_population(rng: np.random.Generator, n: int,
                      priors: PopulationPriors | None = None) -> list[Anatomy]:
    """``n`` subjects named ``subject-0000``, ... drawn from ``priors``."""
    priors = load_population() if priors is None else priors
    drawn = _draw(rng, priors, _demographics(rng, priors, n))
    return _subjects(drawn, [f"subject-{i:04d}" for i in range(n)])


def sample_itg(rng: np.random.Generator, n: int,
               priors: PopulationPriors | None = None) -> np.ndarray:
    """``n`` ITG draws (cm) of the ``sample_anatomy`` model: demographics, then ITG."""
    priors = load_population() if priors is None else priors
    return _draw(rng, priors, _demographics(rng, priors, n), keys=("itg_cm",))["itg_cm"]


def sample_conditioned(rng: np.random.Generator, priors: PopulationPriors | None = None, *,
                       male: bool, tall: bool, high_bmi: bool, old: bool,
                       name: str | None = None) -> Anatomy:
    """A subject of one Table 5.3 class: tall = height > 170.2 cm (5'7"), high BMI =
    BMI > 30, old = age > 50; the demographics come from the priors truncated to the
    class. The default name is the class, e.g. ``male-tall-hibmi-young``."""
    priors = load_population() if priors is None else priors
    sex = "male" if male else "female"
    name = name or "-".join((sex, "tall" if tall else "short", "hibmi" if high_bmi else "lobmi",
                             "old" if old else "young"))
    d = _demographics(rng, priors, 1, sex, classes=(tall, high_bmi, old))
    return sample_anatomy(rng, priors, sex=sex, height_cm=float(d["height_cm"][0]),
                          bmi=float(d["bmi"][0]), age_y=float(d["age_y"][0]), name=name)


def itg_estimate(anatomy: Anatomy, priors: PopulationPriors | None = None) -> float:
    """The ITG (cm) a provider can expect from sex, height, BMI and age alone.

    The prior's mean given the demographics, without its residual: what sizing
    by external measures can know (a cadaver's or patient's true ITG is hidden).
    """
    priors = priors or load_population()
    male = np.array([anatomy.sex == "male"])
    demographics = {"male": male, "height_cm": np.array([anatomy.height_cm]),
                    "bmi": np.array([anatomy.bmi]), "age_y": np.array([anatomy.age_y])}
    p = priors.anatomy.itg_cm
    hp = priors.demographics.height_cm
    shift = p.offset.value + p.height.coef * (
        demographics["height_cm"] - np.where(male, hp.male_mean, hp.female_mean))
    for term, x in ((p.bmi, demographics["bmi"]), (p.age, demographics["age_y"])):
        dx = x - term.ref
        shift = shift + term.coef * (np.maximum(dx, 0.0) if term.hinge else dx)
    return float(np.where(male, p.male_mean, p.female_mean)[0] + shift[0])
