"""The pipeline's results from Python: one loader per file (RUN.h5, FIELDS.h5, LFO.h5, FIT.h5,
CONTINUUM.h5; layouts in docs/FORMATS.md) returning numpy arrays and pandas DataFrames with
their names and units, text as str, and a study folder's runs and files (Study, list_runs).

    import sys; sys.path.insert(0, "python")   # from the repository root
    import leidenfrost_results as lr
    s = lr.Study("results/ci")
    f = s.fields("dissipative", 1.0)
    f.profiles[["z", "phi", "T"]], f.units["T"]      # DataFrame; "d1+2 tau-2" (g d_1)

Uses Debian's python3-h5py, python3-numpy and python3-pandas only.
"""
from ._h5 import WrongFileKind, file_kind
from .loaders import (Continuum, Fields, Fit, Lfo, Run, load_continuum, load_fields, load_fit,
                      load_lfo, load_run)
from .study import Study, list_runs
from .units import unit
from . import mda  # noqa: F401  registers MDAnalysis's format RUNH5 (when it is installed)

__all__ = ["WrongFileKind", "file_kind", "load_run", "load_fields", "load_lfo", "load_fit",
           "load_continuum", "Run", "Fields", "Lfo", "Fit", "Continuum", "Study", "list_runs",
           "unit"]
