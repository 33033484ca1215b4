"""`python -m meshgen`: the same as the `meshgen` command."""

import sys

from meshgen.cli import main

sys.exit(main())
