#!/usr/bin/python3
"""Thin CLI wrapper: unit-pull linear elastic solve of a specimen (protocol elastic).

    /usr/bin/python3 tools/elastic_start_cli.py spec.data -o spec_elastic
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from woodspec.elastic_start import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
