"""Builds the terratyre Python package against the repository's C library.

The library is built first by CMake (scripts/setup.sh does both).  The build
directory is TERRATYRE_BUILD_DIR, or ../build beside this file; the extension
links its static library, so the installed package needs nothing else.
Offline with Debian's packages: pip install --no-build-isolation ./python
"""
import os

import numpy
from setuptools import Extension, setup

here = os.path.dirname(os.path.abspath(__file__))
build = os.path.abspath(os.environ.get("TERRATYRE_BUILD_DIR", os.path.join(here, "..", "build")))
library = os.path.join(build, "libterratyre.a")
if not os.path.exists(library):
    raise SystemExit(f"terratyre: {library} is missing; build the C library first (bash scripts/setup.sh)")

native = Extension(
    "terratyre._native",
    sources=[os.path.join("terratyre", f"_native{part}.c")
             for part in ("", "_common", "_objects", "_contact", "_simulate", "_single_track", "_fit", "_map")],
    # the library too: a rebuilt libterratyre.a relinks the module
    depends=[os.path.join("terratyre", f"_native_{part}.h")
             for part in ("common", "objects", "contact", "simulate", "single_track", "fit", "map")] + [library],
    include_dirs=[os.path.join(here, "..", "include"), os.path.join(build, "include"), numpy.get_include()],
    extra_compile_args=["-std=c11", "-Wall", "-Wextra", "-Werror", "-Wno-missing-field-initializers"],
    # the library's symbols stay inside the module
    extra_link_args=[library, "-Wl,--exclude-libs,ALL", "-lm"],
)

setup(
    name="terratyre",
    version="0.1.0",
    description="Off-road tyre on soft terrain: sinkage, drawbar pull, torque and a quarter car, in C",
    license="MIT",
    packages=["terratyre", "terratyre.map"],
    ext_modules=[native],
    python_requires=">=3.9",
    install_requires=["numpy"],
    entry_points={"console_scripts": ["terratyre-map = terratyre.map.__main__:main"]},
)
