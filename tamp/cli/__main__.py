"""``python -m tamp.cli``, as the `tamp` console script."""

import sys

from tamp.cli import main

sys.exit(main())
