"""Modules only some features need, imported when used: a missing one is
an error naming the feature and the Debian package that brings it."""
import importlib

PACKAGES = {"pandas": "python3-pandas", "rasterio": "python3-rasterio", "dask": "python3-dask",
            "dask.distributed": "python3-distributed", "matplotlib": "python3-matplotlib"}


class MissingModule(ImportError):
    """A module an optional feature needs is not installed."""


def need(module, feature):
    """The module, or MissingModule saying which package to install."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as e:
        if e.name != module and not module.startswith(f"{e.name}."):
            raise  # the module is there but something it imports is broken: say that
        raise MissingModule(f"{feature} needs the Python module {module}, which is not installed: on Debian "
                            f"12, apt-get install {PACKAGES.get(module, module)}") from None
