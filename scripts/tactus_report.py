#!/usr/bin/env python3
"""Builds a self-contained report folder from a scenario run (or a recorded session):
`tactus.report` of the tactus package (python/tactus/report.py), kept here for the commands
that use it, `tactus scenario --report` among them:

  scripts/tactus_report.py DIR

From the source tree it runs the tree's own package first (it needs only matplotlib, so any
Python with matplotlib will do); `--help` of the package's module says what it draws.
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "python"))
from tactus.report import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
