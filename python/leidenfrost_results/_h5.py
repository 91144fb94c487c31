"""What every loader shares: opening a file of the pipeline, knowing its kind, and turning
HDF5 values into Python ones (text as str, numbers as float or int, arrays as numpy arrays)."""
from pathlib import Path

import h5py
import numpy as np

# Each kind of file: the stage that writes it and the loader that reads it.
KINDS = {
    "RUN": ("simulate", "load_run"),
    "FIELDS": ("coarsegrain", "load_fields"),
    "LFO": ("lfo", "load_lfo"),
    "FIT": ("fit", "load_fit"),
    "CONTINUUM": ("continuum", "load_continuum"),
}


class WrongFileKind(ValueError):
    """A file of the pipeline given to the loader of another kind, or an HDF5 file that is
    none of the pipeline's."""


def value(v):
    """An HDF5 attribute or dataset value as Python: bytes -> str, arrays of bytes -> list of
    str, numpy scalars -> float / int, numeric arrays stay numpy arrays."""
    if isinstance(v, bytes):
        return v.decode("utf-8")
    if isinstance(v, np.ndarray):
        if v.dtype.kind in "SO":
            return [value(x) for x in v.tolist()]
        return v
    if isinstance(v, np.generic):
        return v.item()
    return v


def attrs(obj):
    """The attributes of an HDF5 group or dataset as a dict of Python values."""
    return {k: value(v) for k, v in obj.attrs.items()}


def strings(ds):
    """A dataset of strings as a list of str."""
    return [x.decode("utf-8") if isinstance(x, bytes) else str(x) for x in ds[()].tolist()]


def kind_of(h5):
    """The kind of an open file of the pipeline ("RUN", ...), or None."""
    if "h5md" in h5:
        return "RUN"
    creator = value(h5.attrs.get("creator", b""))
    if creator == "granular-leidenfrost coarsegrain":
        return "FIELDS"
    if creator == "granular-leidenfrost continuum":
        return "CONTINUUM"
    if "table" in h5 and "n_diameters" in h5.attrs:
        return "FIT"
    if "spectrum" in h5 and "runs" in h5 and "segment" in h5.attrs:
        return "LFO"
    return None


def file_kind(path):
    """The kind of the file at path: "RUN", "FIELDS", "LFO", "FIT" or "CONTINUUM".
    FileNotFoundError when it does not exist, WrongFileKind when it is not HDF5 or not a
    file of the pipeline."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such file")
    if not h5py.is_hdf5(path):
        raise WrongFileKind(f"{path}: not an HDF5 file")
    with h5py.File(path, "r") as h5:
        kind = kind_of(h5)
    if kind is None:
        raise WrongFileKind(f"{path}: an HDF5 file, but none of the pipeline's "
                            f"({', '.join(k + '.h5' for k in KINDS)})")
    return kind


def open_kind(path, kind):
    """The file at path opened for reading after checking that it is of `kind`; a clear
    error naming the file, what it is and the loader to use otherwise."""
    path = Path(path)
    stage = KINDS[kind][0]
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such file (a {kind}.h5 is written by the "
                                f"{stage} stage; has the pipeline run?)")
    found = file_kind(path)
    if found != kind:
        raise WrongFileKind(f"{path}: a {found}.h5 file (written by {KINDS[found][0]}), not a "
                            f"{kind}.h5; read it with {KINDS[found][1]}()")
    return h5py.File(path, "r")
