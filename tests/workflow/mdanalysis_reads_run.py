"""A 3D grainflow run file opens in MDAnalysis's H5MD reader (Debian's python3-mdanalysis 2.4) with
the positions, velocities, box and times that grainflow wrote (checked against h5py)."""
import subprocess
import sys
import warnings

import h5py
import numpy as np

warnings.filterwarnings("ignore")
import MDAnalysis as mda  # noqa: E402

grainflow, path = sys.argv[1], sys.argv[2]
subprocess.run([grainflow, "run", "--defaults", "--overwrite", "-q", "-o", path, "--set", "system.particles=256",
                "--set", "run.collisions_per_particle=10", "--set", "output.snapshot_interval=5"], check=True)
with h5py.File(path, "r") as f:
    positions = f["particles/all/position/value"][:]
    velocities = f["particles/all/velocity/value"][:]
    times = f["particles/all/position/time"][:]
    edges = f["particles/all/box/edges/value"][:]
u = mda.Universe.empty(256, trajectory=False)
u.load_new(path, format="H5MD", convert_units=False)
traj = u.trajectory
assert traj.n_frames == len(times) == 3, traj.n_frames
for k, ts in enumerate(traj):
    assert np.allclose(ts.positions, positions[k], rtol=0, atol=1e-5), k   # MDAnalysis stores float32
    assert np.allclose(ts.velocities, velocities[k], rtol=1e-6, atol=1e-5), k
    assert np.allclose(ts.dimensions[:3], np.diag(edges[k]), rtol=1e-6), (ts.dimensions, edges[k])
    assert np.allclose(ts.dimensions[3:], 90.0), ts.dimensions
    assert abs(ts.time - times[k]) < 1e-5 * max(1.0, times[k]), (ts.time, times[k])
print(f"MDAnalysis read {traj.n_frames} frames of {u.atoms.n_atoms} particles")
