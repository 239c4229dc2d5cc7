"""`pip install .`: builds the CMake target meshbrep_python (the whole library under it, with the
Python that runs pip) and puts the module and its stubs (python/meshbrep.pyi) into the wheel.
MESHBREP_BUILD_DIR reuses a configured build folder (as it is configured) instead of a fresh one."""
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("MESHBREP_BUILD_DIR")
        if not build:  # a fresh folder, configured for the Python that runs pip
            build = os.path.join(os.path.abspath(self.build_temp), "cmake")
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DMESHBREP_TESTS=OFF",
                                   f"-DPython_EXECUTABLE={os.path.realpath(sys.executable)}"])
        subprocess.check_call(["cmake", "--build", build, "--target", "meshbrep_python", "-j", str(os.cpu_count() or 1)])
        built = [f for f in os.listdir(os.path.join(build, "python")) if f.startswith("meshbrep") and f.endswith(".so")]
        if not built:
            raise RuntimeError(f"no meshbrep module in {build}/python")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy(os.path.join(build, "python", built[0]), target)
        shutil.copy(os.path.join(ROOT, "python", "meshbrep.pyi"), os.path.join(os.path.dirname(target), "meshbrep.pyi"))


setup(ext_modules=[Extension("meshbrep", sources=[])], cmdclass={"build_ext": CMakeBuild}, packages=[], py_modules=[])
