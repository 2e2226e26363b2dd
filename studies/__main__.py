"""``python -m studies list | run NAME [options] | all [options]``."""

import sys

from studies.cli import main

sys.exit(main())
