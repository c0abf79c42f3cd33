"""The one part of the package layout that pyproject.toml cannot say: where the worlds come from.

The world files live in the repository's top-level ``worlds/`` folder (the
one copy, which the README's commands and the tests use). A wheel installs
them as the data package ``decomplex_bt.worlds``, so ``--world apartment``
works from any directory after ``pip install``
(:func:`decomplex_bt.contract.world.resolve_world_path`). pyproject.toml's
``packages.find`` cannot add a package that maps to another folder, so the
package list is made here; everything else (metadata, dependencies, which
data files each package carries) is in pyproject.toml.
"""

from setuptools import find_namespace_packages, setup

setup(
    packages=[*find_namespace_packages(include=["decomplex_bt*"]), "decomplex_bt.worlds"],
    package_dir={"decomplex_bt.worlds": "worlds"},
)
