#!/usr/bin/env python3
"""Copies a Rift HDF5 output file and adds the integer field 'crackmap' (0 intact rock, 1 broken in
tension, 2 broken in shear, 3 water) for share/rift/plot_particles.py, e.g. (tutorial ex10_hydrofrac):
  hydrofrac_crackmap.py out/hydrofrac_00002.h5 final.h5
  plot_particles.py final.h5 --field crackmap --vmin 0 --vmax 3 -o cracks.png
"""
import h5py, numpy as np, sys, shutil
src, dst = sys.argv[1], sys.argv[2]
shutil.copy(src, dst)
with h5py.File(dst, "r+") as f:
    ph = f["phase"][...]; d = f["damage"][...][:, 0]
    m = np.where(ph == 0, 3, np.rint(d)).astype(np.int32)  # 0 intact, 1 tensile, 2 shear, 3 water
    f.create_dataset("crackmap", data=m)
