"""MDAnalysis reader and topology parser for RUN.h5 (H5MD in the study's reduced units).

    import MDAnalysis as mda
    import leidenfrost_results            # registers the format "RUNH5"
    u = mda.Universe("RUN.h5", format="RUNH5")
    u = mda.Universe("RUN.h5", format="RUNH5", unwrap_images=True)   # unwrapped positions

gives a Universe of one atom per particle (masses d^3 [m_1], radii d/2 [d_1]) and a frame per
snapshot (the initial state at t = 0 first, the final state last), with positions [d_1],
velocities [sqrt(g d_1)], box [d_1] and time [sqrt(d_1/g)] as stored (nothing converted). With
unwrap_images=True the positions are position + image * edges (H5MD's image element), continuous
in time: what a mean-squared displacement needs. ts.data holds the frame's step, its periodic
images ("image", [N][3]) and the observables of RUN.h5 sampled at the frame's time (they are
sampled every dt_ts, not per snapshot; absent when no sample falls on the frame).

Importing leidenfrost_results imports this module, which registers the format with MDAnalysis
when MDAnalysis is installed; without MDAnalysis it defines nothing and the package imports as
before. Why a format of its own: MDAnalysis 2.4's H5MDReader knows only the unit strings of its
own table (nm, ps, ...) and raises RuntimeError on any other, with convert_units=False too
(RUN.h5 declares the reduced units d1, tau of H5MD's units module, docs/FORMATS.md); it reads
the box only as the [3][3] matrix of a triclinic box (RUN.h5's box is a cuboid, its edges the
vector H5MD gives cuboids); and MDAnalysis has no H5MD topology parser (its minimal one looks
for a particle group "trajectory"; RUN.h5's is "all"). RunReader is H5MDReader with the units
left undeclared, so that nothing is converted, and the cuboid box read as such.
"""
import h5py
import numpy as np

try:
    from MDAnalysis.coordinates.H5MD import H5MDReader
    from MDAnalysis.core.topology import Topology
    from MDAnalysis.core.topologyattrs import Masses, Radii
    from MDAnalysis.lib.util import store_init_arguments
    from MDAnalysis.topology.base import TopologyReaderBase
except ImportError:  # no MDAnalysis: nothing to register
    H5MDReader = None

FORMAT = "RUNH5"

if H5MDReader is not None:

    class RunReader(H5MDReader):
        """H5MDReader for RUN.h5: reduced units kept as they are, the cuboid box, images."""

        format = FORMAT

        @store_init_arguments
        def __init__(self, filename, convert_units=False, unwrap_images=False, **kwargs):
            if convert_units:
                raise ValueError("RUN.h5 is in reduced units (d_1, sqrt(d_1/g)) that "
                                 "MDAnalysis cannot convert: use convert_units=False")
            self._unwrap = unwrap_images
            self._observable_time = None
            super().__init__(filename, convert_units=False, **kwargs)

        def _translate_h5md_units(self, group, unit):
            """The units stay None: MDAnalysis converts nothing."""

        @staticmethod
        def parse_n_atoms(filename, **kwargs):
            with h5py.File(filename, "r") as f:
                return f["particles/all/position/value"].shape[1]

        def _read_frame(self, frame):
            group = self._particle_group
            if not 0 <= frame < group["position/step"].shape[0]:
                raise IOError(f"{self.filename}: no frame {frame}")
            self._frame = frame
            ts = self.ts
            ts.frame = frame
            self._copy_to_data()
            edges = group["box/edges/value"][frame]
            ts.dimensions = [*edges, 90.0, 90.0, 90.0]
            position = group["position/value"][frame]
            if "image" in group:
                image = group["image/value"][frame]
                ts.data["image"] = image
                if self._unwrap:
                    position = position + image * edges
            elif self._unwrap:
                raise ValueError(f"{self.filename}: no particles/all/image: cannot unwrap")
            ts.positions[:] = position
            ts.velocities[:] = group["velocity/value"][frame]
            return ts

        def _copy_to_data(self):
            """The frame's time and step, and the observables sampled at that time."""
            group, ts = self._particle_group, self.ts
            ts.time = group["position/time"][self._frame]
            ts.data["step"] = group["position/step"][self._frame]
            observables = self._file.get("observables")
            if observables is None or not len(observables):
                return
            if self._observable_time is None:  # one time for all of them (hard links)
                first = next(iter(observables.values()))
                self._observable_time = first["time"][()]
            times = self._observable_time
            i = int(np.searchsorted(times, ts.time))
            found = i < len(times) and abs(times[i] - ts.time) <= 1e-9 * max(1.0, abs(ts.time))
            for name, element in observables.items():
                if found:
                    ts.data[name] = element["value"][i]
                else:
                    ts.data.pop(name, None)

    class RunParser(TopologyReaderBase):
        """The particles of RUN.h5: one atom each, with its mass and radius."""

        format = FORMAT

        def parse(self, **kwargs):
            with h5py.File(self.filename, "r") as f:
                particles = f["particles/all"]
                masses = np.asarray(particles["mass"][()], dtype=float)
                radii = np.asarray(particles["diameter"][()], dtype=float) / 2
            return Topology(len(masses), 1, 1, attrs=[Masses(masses), Radii(radii)])
