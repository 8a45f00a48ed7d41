"""Builds the extension with the project's own CMake build (into build/, as tools/setup.sh does)
before setuptools copies the package; everything else is in pyproject.toml."""
import os
import subprocess

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))


class build_with_cmake(build_py):
    def run(self):
        build = os.path.join(ROOT, "build")
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release"])
        subprocess.check_call(["cmake", "--build", build, "--target", "_neuroloop", "-j", str(os.cpu_count() or 1)])
        super().run()


class with_extension(Distribution):
    """The wheel holds a compiled module: tag it for this Python and platform."""

    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": build_with_cmake}, distclass=with_extension)
