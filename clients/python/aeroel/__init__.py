"""aeroel: the Python side of the aeroel project (docs/service.md, "Clients").

- aeroel.client: the client of the aeroeld REST API (standard library only);
- aeroel.cli: its command line (`aeroel-client`, `python3 -m aeroel`);
- aeroel.plots: the project's figures on matplotlib, for the client's `plot` command and
  the scripts/plot_*.py;
- aeroel.outputs: the output directory of `aeroel run` read into those figures' data.

Only aeroel.plots needs matplotlib, and only when it draws.
"""

from .client import FINISHED, AeroelError, Client, Event

__all__ = ["AeroelError", "Client", "Event", "FINISHED"]
__version__ = "0.1.0"  # the project's (CMakeLists.txt)
