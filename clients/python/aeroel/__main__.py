"""python3 -m aeroel: the client's command line (aeroel.cli)."""

import sys

from .cli import main

sys.exit(main())
