"""``python -m studies list | run NAME [options] | all [options]``."""

import sys

from studies.cli import main

# Guarded: worker processes (spawned for parallel simulations) import this module.
if __name__ == "__main__":
    sys.exit(main())
