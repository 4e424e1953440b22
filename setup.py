"""The C++ half of `pip install .`: pyproject.toml's metadata, and a build_ext that runs the
project's CMake for the _testbed target and puts the extension it built into the wheel.

TESTBED_BUILD_DIR names a CMake build tree to build in (CI and the tests pass the one
`scripts/setup` made, so only _testbed is built again when it is stale); without it the
tree is build/pip beside the sources, configured for the interpreter running pip.
"""

import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
# setuptools' own folders, kept out of the folders CMake builds in.
SETUPTOOLS_DIR = os.path.join("build", "setuptools")
os.makedirs(os.path.join(HERE, SETUPTOOLS_DIR), exist_ok=True)


def project_version():
    with open(os.path.join(HERE, "CMakeLists.txt")) as f:
        match = re.search(r"project\(testbed VERSION ([0-9.]+)", f.read())
    if not match:
        sys.exit("setup.py: no 'project(testbed VERSION x.y.z' line in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        tree = os.environ.get("TESTBED_BUILD_DIR") or os.path.join(HERE, "build", "pip")
        if not os.path.exists(os.path.join(tree, "CMakeCache.txt")):
            subprocess.check_call([
                "cmake", "-S", HERE, "-B", tree, "-DCMAKE_BUILD_TYPE=Release",
                "-DTESTBED_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}",
            ])
        subprocess.check_call(["cmake", "--build", tree, "--target", "_testbed",
                               "-j", str(os.cpu_count() or 2)])
        built = glob.glob(os.path.join(tree, "python", "testbed", "_testbed*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _testbed*.so in {tree}/python/testbed, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)
        # The interpreter the extension was built for, which __init__.py names when another
        # one imports it.
        info = os.path.join(tree, "python", "testbed", "_build_info.py")
        shutil.copyfile(info, os.path.join(os.path.dirname(target), "_build_info.py"))


setup(
    version=project_version(),
    ext_modules=[Extension("testbed._testbed", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": SETUPTOOLS_DIR}, "egg_info": {"egg_base": SETUPTOOLS_DIR}},
)
