"""Builds the tactus package with the LCM types generated from the repository's .lcm files.

The types are not kept in the source tree: `lcm-gen --python` writes the package
`tactus_lcm` into the build folder from src/comms/lcmtypes (or $TACTUS_LCM_TYPES), so a
wheel always matches the daemon it was built beside.
"""
import os
import pathlib
import re
import shutil
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = pathlib.Path(__file__).resolve().parent
LCM_TYPES = pathlib.Path(os.environ.get("TACTUS_LCM_TYPES", HERE.parent / "src" / "comms" / "lcmtypes"))


class BuildWithLcmTypes(build_py):
    def run(self):
        super().run()
        files = sorted(LCM_TYPES.glob("*.lcm"))
        if not files:
            raise SystemExit(f"tactus: no .lcm files in {LCM_TYPES} (set TACTUS_LCM_TYPES)")
        lcm_gen = shutil.which("lcm-gen")
        if lcm_gen is None:
            raise SystemExit("tactus: lcm-gen not found; install it (Debian: apt-get install liblcm-bin)")
        subprocess.run([lcm_gen, "--python", "--ppath", self.build_lib, *map(str, files)], check=True)
        for py in (pathlib.Path(self.build_lib) / "tactus_lcm").glob("*.py"):
            fix_boolean_arrays(py)


# lcm-gen 1.3.1 (Debian 12's) decodes a boolean array as `map(bool, ...)`: under Python 3 a
# one-shot iterator, not a list (`status.in_contact[0]` raises TypeError). Later lcm-gens
# (PyPI's lcm 1.5 ships one) write a list; rewrite the old form so either gives lists.
_BOOL_MAP = re.compile(r"map\(bool, (struct\.unpack\([^()]*\([^()]*\)\))\)")


def fix_boolean_arrays(path):
    text = path.read_text()
    fixed = _BOOL_MAP.sub(r"[bool(b) for b in \1]", text)
    if fixed != text:
        path.write_text(fixed)


setup(cmdclass={"build_py": BuildWithLcmTypes})
