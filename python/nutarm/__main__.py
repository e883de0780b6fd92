"""``python -m nutarm``: the command line."""

import sys

from nutarm.cli import main

sys.exit(main())
