#!/usr/bin/env python3
"""The Python client of tactusd on the command line: now `tactus-client` of the tactus
package (python/, installed in .venv by scripts/bootstrap.sh). This script is kept for the
commands that used it:

  .venv/bin/python scripts/tactus_client.py status [--url URL] [--prefix P]
  .venv/bin/python scripts/tactus_client.py send KIND [--client ID] [...]

It runs the package's CLI (python/tactus/cli.py; `--help` lists every flag). Outside .venv
it falls back to the source tree's package, with the LCM types on PYTHONPATH (the CMake
build's build/generated/python), as before.
"""
import pathlib
import sys

try:
    from tactus.cli import main
except ImportError:
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "python"))
    from tactus.cli import main

if __name__ == "__main__":
    sys.exit(main())
