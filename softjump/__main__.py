"""`python -m softjump` is the `softjump` command."""

import sys

from softjump.cli import main

sys.exit(main())
