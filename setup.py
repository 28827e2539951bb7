"""setuptools hook for the one thing pyproject.toml cannot say: the repository's presets/
(tyre and road files) is installed as the package data ``explorer/presets/``, so that a
plain ``pip install .`` serves the default preset (explorer.app looks there first, then
in the source tree)."""

from setuptools import find_namespace_packages, setup

setup(
    packages=[
        *find_namespace_packages(include=["models", "models.*", "explorer", "explorer.*"],
                                 exclude=["*.__pycache__"]),
        "explorer.presets",
    ],
    package_dir={"explorer.presets": "presets"},
)
