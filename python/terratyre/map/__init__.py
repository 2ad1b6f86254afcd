"""Mobility maps over terrain rasters (``python3 -m terratyre.map``):
go / no-go, sinkage, drawbar-pull coefficient and gradeability per cell of
a soil-class GeoTIFF and an elevation GeoTIFF, tiles as tasks on Dask.
See docs/maps.md."""
from .cells import BANDS, NODATA, evaluate_cells, slope_degrees
from .run import MapError, read_classes, read_vehicle, run_map
from .synth import synthesize

__all__ = ["BANDS", "NODATA", "MapError", "evaluate_cells", "read_classes", "read_vehicle", "run_map",
           "slope_degrees", "synthesize"]
