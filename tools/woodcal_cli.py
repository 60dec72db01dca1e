#!/usr/bin/python3
"""Thin CLI wrapper: calibrate the lattice to target moduli (see doc/paper_deviations.md).

    /usr/bin/python3 tools/woodcal_cli.py --cell-shape graded
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from woodcal.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
