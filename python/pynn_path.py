"""Makes `import pyNN.neuroloop` find this repository's backend (python/pynn_neuroloop), as
`pip install` would place it inside the pyNN package. Imported from the user site's
neuroloop.pth at interpreter start: it only registers a finder, so it costs nothing until a
script imports pyNN.neuroloop."""

import importlib.abc
import importlib.util
import os
import sys

_HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "pynn_neuroloop")


class _Finder(importlib.abc.MetaPathFinder):
    def find_spec(self, fullname, path=None, target=None):
        if fullname != "pyNN.neuroloop":
            return None
        return importlib.util.spec_from_file_location(fullname, os.path.join(_HERE, "__init__.py"),
                                                      submodule_search_locations=[_HERE])


if not any(isinstance(f, _Finder) for f in sys.meta_path):
    sys.meta_path.insert(0, _Finder())
