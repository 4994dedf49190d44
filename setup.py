"""Builds the extension afcis._afcis with CMake for `pip install .` (pyproject.toml).

The extension is built in ./build, the tree `.ci/setup` builds (configured
like it, Release, when there is none yet), so that an installed checkout
installs in seconds and the two never build the same objects twice.
AFCIS_CMAKE_BUILD_DIR=DIR builds in another tree; AFCIS_JOBS sets the build
jobs (default 2); CMAKE_ARGS adds configure arguments (for example
-DAFCIS_BUILD_TESTS=OFF without GoogleTest). ccache is used when on PATH.
"""
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    return re.search(r"project\(afcis VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = pathlib.Path(os.environ.get("AFCIS_CMAKE_BUILD_DIR", ROOT / "build")).resolve()
        if not (build_dir / "CMakeCache.txt").exists():
            configure = ["cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                         f"-DPython3_EXECUTABLE={sys.executable}"]
            if shutil.which("ccache"):
                configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            subprocess.run(configure + shlex.split(os.environ.get("CMAKE_ARGS", "")), check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "afcis_python",
                        "-j", os.environ.get("AFCIS_JOBS", "2")], check=True)
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        built = build_dir / "python" / "afcis" / target.name
        if not built.exists():
            found = [p.name for p in (build_dir / "python" / "afcis").glob("_afcis*.so")]
            sys.exit(f"setup.py: {built} was not built (found: {found or 'nothing'}): {build_dir} is "
                     f"configured for another Python than {sys.executable}, or pybind11-dev is missing; "
                     "set AFCIS_CMAKE_BUILD_DIR to a new folder")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)

setup(version=project_version(),
      options={"build": {"build_base": "build/setuptools"}, "egg_info": {"egg_base": "build/setuptools"}},
      ext_modules=[Extension("afcis._afcis", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
