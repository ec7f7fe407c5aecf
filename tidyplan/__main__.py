"""`python -m tidyplan` runs the CLI."""

import sys

from tidyplan.cli import main

sys.exit(main())
