"""setuptools' half of `pip install .` (pyproject.toml): the extension
rrrt._rrrt and the OSMesa renderer module come from the CMake build,
configured for the interpreter running pip; the package's pure files
(apps/python/rrrt/) from the source tree. Build files go to build-pip/."""
import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
# Beside ./build, at the same depth, so ccache serves the objects of a
# release build already made (its paths are relative to the source).
BUILD = os.path.join(ROOT, "build-pip")


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        return re.search(r"project\(rrrt VERSION ([0-9.]+)", f.read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        cmake_dir = BUILD
        env = dict(os.environ, CCACHE_BASEDIR=ROOT)
        subprocess.run(["cmake", "-S", ROOT, "-B", cmake_dir, "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython3_EXECUTABLE={sys.executable}", "-DRRRT_BUILD_TESTS=OFF",
                        "-DRRRT_BUILD_BENCHMARKS=OFF", "-DRRRT_BUILD_EXAMPLES=OFF"], check=True, env=env)
        subprocess.run(["cmake", "--build", cmake_dir, "--target", "rrrt_python", "rrrt_osmesa", "-j",
                        str(os.cpu_count() or 1)], check=True, env=env)
        target = os.path.dirname(os.path.abspath(self.get_ext_fullpath(ext.name)))
        os.makedirs(target, exist_ok=True)
        package = os.path.join(cmake_dir, "apps", "python", "rrrt")
        built = [f for f in os.listdir(package) if f.startswith("_rrrt.")]
        if len(built) != 1:
            sys.exit(f"setup.py: expected one compiled module in {package}, found {built}")
        shutil.copy2(os.path.join(package, built[0]), self.get_ext_fullpath(ext.name))
        # The modules (the renderer, the approximate backends, the video
        # encoder: each built with the Python module) beside the compiled one,
        # where geometry/module_path.cpp looks; the build tree has them in
        # LIBDIR/rrrt/.
        modules = glob.glob(os.path.join(cmake_dir, "lib*", "rrrt", "librrrt_*.so"))
        if not any(m.endswith("librrrt_osmesa.so") for m in modules):
            sys.exit(f"setup.py: no OSMesa module in {cmake_dir}/LIBDIR/rrrt (found {modules})")
        for module in modules:
            shutil.copy2(module, target)


setup(
    version=project_version(),
    packages=["rrrt"],
    package_dir={"rrrt": "apps/python/rrrt"},
    package_data={"rrrt": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("rrrt._rrrt", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": os.path.join("build-pip", "setuptools")},
             "egg_info": {"egg_base": os.path.join("build-pip", "setuptools")}},
)
