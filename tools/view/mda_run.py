"""MDAnalysis reader and topology parser for RUN.h5 (H5MD in the study's reduced units).

    import sys; sys.path.insert(0, "tools/view")
    import MDAnalysis as mda, mda_run
    u = mda.Universe("RUN.h5", format="RUNH5")

gives a Universe of one atom per particle (masses d^3 [m_1], radii d/2 [d_1]) and a frame per
snapshot, with positions [d_1], velocities [sqrt(g d_1)], box [d_1] and time [sqrt(d_1/g)] as
stored (nothing converted). Importing this module registers the format "RUNH5" with MDAnalysis.
Why a format of its own: MDAnalysis 2.4's H5MDReader knows only the unit strings of its own
table (nm, ps, ...) and raises RuntimeError on any other, with convert_units=False too (RUN.h5
declares the reduced units d1, tau of H5MD's units module, docs/FORMATS.md); and MDAnalysis has
no H5MD topology parser (its minimal one looks for a particle group "trajectory"; RUN.h5's is
"all"). RunReader is H5MDReader with the units left undeclared, so that nothing is converted.
"""
import h5py
import numpy as np
from MDAnalysis.coordinates.H5MD import H5MDReader
from MDAnalysis.core.topology import Topology
from MDAnalysis.core.topologyattrs import Masses, Radii
from MDAnalysis.topology.base import TopologyReaderBase

FORMAT = "RUNH5"


class RunReader(H5MDReader):
    """H5MDReader for RUN.h5: reduced units, kept as they are."""

    format = FORMAT

    def __init__(self, filename, convert_units=False, **kwargs):
        if convert_units:
            raise ValueError("RUN.h5 is in reduced units (d_1, sqrt(d_1/g)) that MDAnalysis "
                             "cannot convert: use convert_units=False")
        super().__init__(filename, convert_units=False, **kwargs)

    def _translate_h5md_units(self, group, unit):
        """The units stay None: MDAnalysis converts nothing."""

    @staticmethod
    def parse_n_atoms(filename, **kwargs):
        with h5py.File(filename, "r") as f:
            return f["particles/all/position/value"].shape[1]


class RunParser(TopologyReaderBase):
    """The particles of RUN.h5: one atom each, with its mass and radius."""

    format = FORMAT

    def parse(self, **kwargs):
        with h5py.File(self.filename, "r") as f:
            particles = f["particles/all"]
            masses = np.asarray(particles["mass"][()], dtype=float)
            radii = np.asarray(particles["diameter"][()], dtype=float) / 2
        return Topology(len(masses), 1, 1, attrs=[Masses(masses), Radii(radii)])
