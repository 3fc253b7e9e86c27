"""Builds the tactus package with the LCM types generated from the repository's .lcm files.

The types are not kept in the source tree: `lcm-gen --python` writes the package
`tactus_lcm` into the build folder from src/comms/lcmtypes (or $TACTUS_LCM_TYPES), so a
wheel always matches the daemon it was built beside.
"""
import os
import pathlib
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


setup(cmdclass={"build_py": BuildWithLcmTypes})
