#!/usr/bin/python3
"""Thin CLI wrapper: unit-pull linear elastic solve of a specimen (protocol elastic).

    /usr/bin/python3 tools/elastic_start_cli.py spec.data -o spec_elastic [--serve SOCKET]
    /usr/bin/python3 tools/elastic_start_cli.py --via SOCKET spec.data -o ... --broken ...
    /usr/bin/python3 tools/elastic_start_cli.py --stop SOCKET

--via sends the solve to the server a --serve call left running (tools/solver_service.py)
before numpy is imported; without a server there it solves in this process.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import solver_service  # noqa: E402  (standard library only)

if __name__ == "__main__":
    argv = sys.argv[1:]
    if argv[:1] == ["--stop"] and len(argv) == 2:
        solver_service.stop(argv[1])
        sys.exit(0)
    if argv[:1] == ["--via"] and len(argv) >= 2:
        rc = solver_service.forward(argv[1], argv[2:])
        if rc is not None:
            sys.exit(rc)
        argv = argv[2:]
    from woodspec.elastic_start import main  # noqa: E402
    sys.exit(main(argv))
