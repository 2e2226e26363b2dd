"""Small pieces shared by every plant.

* ``units``: unit factors (``KPA``, ``CM``, ...): multiply to get SI, divide to go back.
* ``validation``: argument checks (``require_positive``, ``require_in_range``, ...)
  and declared field domains (``field(60.0, check=positive)``, ``validate_fields``)
  that raise ``ValueError`` naming the parameter, its value and what is allowed.
* ``parallel``: ``process_map`` (jobs in worker processes, a progress bar, one BLAS
  thread per worker) and ``single_blas_thread``.
"""

__all__ = ["units", "validation", "parallel"]
