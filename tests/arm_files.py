"""A small, quick arm (four segments, one antagonistic pair) as arms-file text, for tests."""


def small_arm(name: str) -> str:
    """The YAML entry of the small arm, named ``name``."""
    return f"""\
{name}:
  name: {name}
  length_cm: 30.0
  segment_count: 4
  body_diameter_cm: 3.0
  body_mass_g: 30.0
  muscles:
    - {{angle_deg: 0.0, diameter_cm: 1.5}}
    - {{angle_deg: 180.0, diameter_cm: 1.5}}
  antagonist_pairs: [[0, 1]]
  muscle_force_factor: 0.3
"""
