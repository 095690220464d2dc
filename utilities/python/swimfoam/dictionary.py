# swimFoam: bio-inspired swimmer simulation on OpenFOAM
# Copyright (C) 2026 swimFoam developers
# License: GPL-3.0-or-later (see LICENSE)
"""Entries of OpenFOAM dictionaries, read by OpenFOAM's foamDictionary.

foamDictionary parses the file as OpenFOAM does (comments, #include,
$variables, #calc are resolved by OpenFOAM itself), so a script sees the
value the solver sees. Entries are scoped "a/b/c". It needs OpenFOAM's
environment (etc/bashrc).
"""

import os
import shutil
import subprocess

from .errors import InputError


class DictionaryError(InputError, RuntimeError):
    """A dictionary or entry foamDictionary cannot read"""


def foam_dictionary(path, *args):
    """The output of foamDictionary path args...; DictionaryError with
    foamDictionary's message if it fails."""
    exe = shutil.which("foamDictionary")
    if exe is None:
        raise DictionaryError("foamDictionary not found: source swimFoam's "
                              "etc/bashrc")
    result = subprocess.run([exe, str(path), *args], capture_output=True,
                            text=True)
    if result.returncode != 0:
        message = " ".join((result.stderr + result.stdout).split())
        raise DictionaryError("foamDictionary %s %s: %s"
                              % (path, " ".join(args), message))
    return result.stdout.strip()


def value(path, entry):
    """The value of an entry as foamDictionary writes it (a string), with
    17 significant digits (foamDictionary's default, 6, would round
    numbers)."""
    return foam_dictionary(path, "-precision", "17", "-entry", entry,
                           "-value")


def scalar(path, entry):
    """A scalar entry as a float."""
    text = value(path, entry)
    try:
        return float(text)
    except ValueError:
        raise DictionaryError("%s: entry %s is '%s', not a number"
                              % (path, entry, text)) from None


def vector(path, entry):
    """A vector entry "(x y z)" (or a field's "uniform (x y z)") as a tuple
    of floats."""
    text = value(path, entry)
    words = text.split(None, 1)
    given = words[1] if len(words) == 2 and words[0] == "uniform" else text
    try:
        return tuple(float(v) for v in given.strip("()").split())
    except ValueError:
        raise DictionaryError("%s: entry %s is '%s', not a vector"
                              % (path, entry, text)) from None


def scalar_list(path, entry):
    """A list of scalars "(a b ...)" (foamDictionary writes a list of
    more than one value with its size first, "2(a b)") as a list of
    floats."""
    text = value(path, entry)
    start, end = text.find("("), text.rfind(")")
    try:
        if start < 0 or end < start or (text[:start] and
                                        int(text[:start]) < 0):
            raise ValueError
        values = [float(v) for v in text[start + 1:end].split()]
        if text[:start] and int(text[:start]) != len(values):
            raise ValueError
    except ValueError:
        raise DictionaryError("%s: entry %s is '%s', not a list of numbers"
                              % (path, entry, text)) from None
    return values


def word(path, entry):
    """A word entry as a string."""
    return value(path, entry)


def keywords(path, entry=None):
    """The keywords of the dictionary (or of its sub-dictionary entry), in
    the file's order; the file's FoamFile header is no keyword of it."""
    args = ["-keywords"] + (["-entry", entry] if entry else [])
    words = foam_dictionary(path, *args).split()
    return words if entry else [w for w in words if w != "FoamFile"]


def school_swimmers(case):
    """The swimmers of a school case (the keywords of swimmerMotionCoeffs/
    swimmers in constant/dynamicMeshDict), read in the case's directory:
    its dictionaries may include files by $FOAM_CASE."""
    here, pwd = os.getcwd(), os.environ.get("PWD")
    os.chdir(case)
    os.environ["PWD"] = os.getcwd()
    try:
        return keywords(os.path.join("constant", "dynamicMeshDict"),
                        "swimmerMotionCoeffs/swimmers")
    finally:
        os.chdir(here)
        if pwd is not None:
            os.environ["PWD"] = pwd


def found(path, entry):
    """Whether the entry exists."""
    try:
        foam_dictionary(path, "-entry", entry)
    except DictionaryError:
        return False
    return True


class Dictionary:
    """One dictionary file, optionally scoped to a sub-dictionary:
    Dictionary("constant/dynamicMeshDict", "swimmerMotionCoeffs/kinematics")
    .scalar("frequency")."""

    def __init__(self, path, scope=""):
        self.path = str(path)
        self.scope = scope.strip("/")

    def _entry(self, entry):
        return "%s/%s" % (self.scope, entry) if self.scope else entry

    def sub(self, entry):
        return Dictionary(self.path, self._entry(entry))

    def value(self, entry):
        return value(self.path, self._entry(entry))

    def scalar(self, entry, default=None):
        if default is not None and not self.found(entry):
            return default
        return scalar(self.path, self._entry(entry))

    def vector(self, entry):
        return vector(self.path, self._entry(entry))

    def scalar_list(self, entry):
        return scalar_list(self.path, self._entry(entry))

    def word(self, entry):
        return word(self.path, self._entry(entry))

    def found(self, entry):
        return found(self.path, self._entry(entry))

    def keywords(self):
        return keywords(self.path, self.scope or None)
