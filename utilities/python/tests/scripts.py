# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""swimFoam's utilities/scripts (executables without a .py suffix) loaded as
modules, so that the tests call their functions."""

import importlib.machinery
import importlib.util
import os

DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                   os.pardir, os.pardir, "scripts")


def load(name):
    """The script utilities/scripts/NAME as a module."""
    loader = importlib.machinery.SourceFileLoader(name, os.path.join(DIR, name))
    spec = importlib.util.spec_from_loader(name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module
