"""Small pieces shared by every plant.

* ``units``: unit factors (``KPA``, ``CM``, ...): multiply to get SI, divide to go back.
* ``validation``: argument checks (``require_positive``, ``require_in_range``, ...)
  and declared field domains (``field(60.0, check=positive)``, ``validate_fields``)
  that raise ``ValueError`` naming the parameter, its value and what is allowed.
"""

__all__ = ["units", "validation"]
