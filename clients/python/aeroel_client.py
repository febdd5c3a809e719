#!/usr/bin/env python3
"""The client as it was called before it became the package aeroel (clients/python/aeroel):
`from aeroel_client import Client` and `python3 clients/python/aeroel_client.py submit ...`
keep working, as the README and docs/service.md call them. Standard library only."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from aeroel.cli import main  # noqa: E402
from aeroel.client import *  # noqa: E402,F401,F403
from aeroel.client import __all__  # noqa: E402,F401

if __name__ == "__main__":
    sys.exit(main())
