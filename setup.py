"""Packages: the library ``pnmp`` and the application ``pnmp_app``, whose code lives in ``pipelines/`` (the
project layout's folder for the stages) under an import name that cannot collide with other projects'."""

from setuptools import find_packages, setup

setup(packages=[*find_packages(include=["pnmp", "pnmp.*"]), "pnmp_app"], package_dir={"pnmp_app": "pipelines"})
