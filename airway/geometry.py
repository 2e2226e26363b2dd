"""Sagittal-plane layout of an airway, from its anatomy and tissue (SI units).

World frame W: origin at the upper incisors, x posterior (into the mouth), y
superior, z out of the sagittal plane. The oral axis runs along +x to the
posterior pharyngeal wall (PPW); there the airway turns inferiorly by
``turn`` (about 85 deg with a freely positioned head, sharper when the neck
cannot move). Below the turn, points are written in pharynx coordinates
(a, b): ``a`` is the depth along the PPW from the corner, ``b`` the distance
anterior of the PPW, so that a point is ``corner + a u + b n``.

Along the anterior side, going down: the tongue base down to its lower end
``a_vallecula``, the vallecula (the pocket, ``vallecula_depth_cm`` deep, between
that end and the glossoepiglottic fold at the hinge) and the epiglottis hinge at
depth ``a_hinge``, the laryngeal inlet (centred on the
depth ``a_glottis`` that the incisor-to-glottis distance sets) down to the
arytenoid top ``a_arytenoid``, then the party wall (cricoid plate and
posterior tracheal wall) that separates the esophagus (posterior, b below
``esophagus_open``) from the trachea (anterior). Layout constants that no
anatomy study pins down are in ``Layout`` with their reasons.
"""

import dataclasses as dc

import numpy as np

from airway.anatomy import Anatomy, tongue_scale
from airway.tissue import Tissue
from plants.common.units import CM


@dc.dataclass
class Layout:
    """Layout constants of the proxy (cm, deg), chosen, not measured [U].

    Attributes:
        turn_free_deg: oral-to-pharyngeal turn with a mobile, extended neck;
            the sniffing position brings the axes toward alignment.
        turn_locked_deg: the turn with a locked neck (rigor, C-collar).
        reference_offset_cm: distance from the PPW of the path along which
            the incisor-to-glottis distance is measured (an ETT's centreline).
        oral_channel_cm: height of the oral channel a mouthpiece holds open.
        party_wall_cm: thickness of the cricoid plate and posterior tracheal
            wall between esophagus and trachea.
        cords_below_arytenoid: depth of the cords below the arytenoid top per
            unit of arytenoid height: the vocal folds attach to the vocal
            processes at the arytenoids' base, so taller arytenoids put them
            deeper (0.6 cm at the 0.8 cm median height).
        epiglottis_fold_deg: tilt beyond which the epiglottis covers the
            inlet (folded down).
        lower_length_cm: length of esophagus and trachea modelled.
        vallecula_share_max: the largest share of the span from the oral
            channel down to the epiglottis hinge that the vallecula takes; the
            rest is the tongue base's face (binds in short pharynges only).
    """

    turn_free_deg: float = 85.0
    turn_locked_deg: float = 110.0
    reference_offset_cm: float = 1.0
    oral_channel_cm: float = 2.2
    party_wall_cm: float = 1.2
    cords_below_arytenoid: float = 0.75
    epiglottis_fold_deg: float = 95.0
    lower_length_cm: float = 10.0
    vallecula_share_max: float = 0.5


@dc.dataclass(frozen=True)
class AirwayGeometry:
    """Landmarks (m, rad) of one airway at rest.

    Pharynx depths ``a_*`` are below the oral axis, ``b_*`` anterior of the PPW.
    ``tongue_scale`` is the tongue's linear size relative to a reference tongue,
    ``airway.anatomy.tongue_scale``; ``a_vallecula`` is the tongue base's
    lower end, the rim of the vallecula, ``vallecula_depth_cm`` above the hinge
    (at most ``Layout.vallecula_share_max`` of the span from the oral channel).
    """

    turn: float
    corner: np.ndarray
    u: np.ndarray
    n: np.ndarray
    oral_depth: float
    oral_half_height: float
    gap_open: float
    tongue_rest: float
    tongue_scale: float
    a_vallecula: float
    a_hinge: float
    a_glottis: float
    a_arytenoid: float
    a_cords: float
    b_hinge: float
    epiglottis_length: float
    epiglottis_thickness: float
    epiglottis_rest: float
    epiglottis_fold: float
    esophagus_open: float
    party_wall: float
    trachea_diameter: float
    cord_gap: float
    lower_length: float

    def point(self, a, b) -> np.ndarray:
        """World (x, y) of pharynx coordinates; broadcasts over arrays."""
        a, b = np.asarray(a, float), np.asarray(b, float)
        return self.corner + a[..., None] * self.u + b[..., None] * self.n

    def local(self, xy) -> np.ndarray:
        """Pharynx coordinates (a, b) of world points (..., 2)."""
        d = np.asarray(xy, float) - self.corner
        return np.stack([d @ self.u, d @ self.n], axis=-1)

    def heading(self) -> float:
        """Heading (rad, from +x) of the pharyngeal axis, down the PPW."""
        return float(np.arctan2(self.u[1], self.u[0]))

    @property
    def trachea_posterior(self) -> float:
        """b of the trachea's posterior wall at rest."""
        return self.esophagus_open + self.party_wall

    @property
    def trachea_anterior(self) -> float:
        return self.trachea_posterior + self.trachea_diameter

    def epiglottis_tip(self, tilt: float) -> np.ndarray:
        """(a, b) of the epiglottis tip at a posterior tilt (rad) from the axis."""
        return np.array([self.a_hinge - self.epiglottis_length * np.cos(tilt),
                         self.b_hinge - self.epiglottis_length * np.sin(tilt)])


def pharyngeal_turn(mobility: float, layout: Layout | None = None) -> float:
    """The oral-to-pharyngeal turn (rad) for a neck mobility in [0, 1]."""
    layout = layout or Layout()
    deg = layout.turn_free_deg + (layout.turn_locked_deg - layout.turn_free_deg) * (1 - mobility)
    return float(np.deg2rad(deg))


def airway_geometry(anatomy: Anatomy, tissue: Tissue, neck_mobility: float | None = None,
                    layout: Layout | None = None) -> AirwayGeometry:
    """Lays out the airway; ``neck_mobility`` overrides the tissue's (a C-collar)."""
    layout = layout or Layout()
    mobility = tissue.neck_mobility if neck_mobility is None else neck_mobility
    turn = pharyngeal_turn(mobility, layout)
    u = np.array([np.cos(-turn), np.sin(-turn)])
    n = np.array([u[1], -u[0]])
    oral = anatomy.oral_depth_cm * CM
    offset = layout.reference_offset_cm * CM
    a_glottis = anatomy.itg_cm * CM - (oral - offset)
    inlet = anatomy.inlet_length_cm * CM
    gap = anatomy.pharynx_gap_cm * CM
    a_hinge = a_glottis - inlet / 2
    half = layout.oral_channel_cm * CM / 2
    if a_hinge < half:
        raise ValueError(
            f"itg_cm = {anatomy.itg_cm:g} leaves the glottis only {a_glottis / CM:.2f} cm below "
            f"the oral axis for oral_depth_cm = {anatomy.oral_depth_cm:g}; the epiglottis would "
            "sit in the oral cavity")
    # A deep vallecula in a short pharynx would leave no tongue base face above it.
    a_vallecula = a_hinge - min(anatomy.vallecula_depth_cm * CM,
                                layout.vallecula_share_max * (a_hinge - half))
    a_arytenoid = a_glottis + inlet / 2
    return AirwayGeometry(
        turn=turn, corner=np.array([oral, 0.0]), u=u, n=n, oral_depth=oral,
        oral_half_height=layout.oral_channel_cm * CM / 2, gap_open=gap,
        tongue_rest=tissue.lumen_open_fraction * gap, tongue_scale=tongue_scale(anatomy),
        a_vallecula=a_vallecula, a_hinge=a_hinge, a_glottis=a_glottis,
        a_arytenoid=a_arytenoid,
        a_cords=a_arytenoid + layout.cords_below_arytenoid * anatomy.arytenoid_height_cm * CM,
        b_hinge=0.9 * gap, epiglottis_length=anatomy.epiglottis_length_cm * CM,
        epiglottis_thickness=anatomy.epiglottis_thickness_mm * 1e-3,
        epiglottis_rest=np.deg2rad(tissue.epiglottis_rest_deg),
        epiglottis_fold=np.deg2rad(layout.epiglottis_fold_deg),
        esophagus_open=tissue.esophagus_open_cm * CM, party_wall=layout.party_wall_cm * CM,
        trachea_diameter=anatomy.trachea_diameter_cm * CM, cord_gap=tissue.cord_gap_cm * CM,
        lower_length=layout.lower_length_cm * CM)


def epiglottis_hinge_stiffness(anatomy: Anatomy, tissue: Tissue) -> float:
    """Rotational stiffness (N m / rad) of the epiglottis as a cantilever: 3 E I / L."""
    width = tissue.epiglottis_width_cm * CM
    thickness = anatomy.epiglottis_thickness_mm * 1e-3
    ei = tissue.epiglottis_modulus_mpa * 1e6 * width * thickness**3 / 12.0
    return 3.0 * ei / (anatomy.epiglottis_length_cm * CM)
