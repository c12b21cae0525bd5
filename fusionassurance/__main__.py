"""``python -m fusionassurance ...``: the command line (``fusionassurance.cli``)."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main(prog="fusionassurance"))
