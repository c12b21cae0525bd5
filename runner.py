#!/usr/bin/env python3
from fusionassurance.cli import main  # the command line: fusionassurance/cli.py, also the `fusionassurance` command
if __name__ == "__main__": raise SystemExit(main(prog="runner.py"))  # noqa: E701
