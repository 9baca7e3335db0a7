#!/usr/bin/env python3
"""scipy as the oracle for romscope's Euler decomposition (docs/architecture.md §5.1).

Random rotations, rotations built near and at gimbal lock, and axis-aligned ones are decomposed
by romscope (via euler_dump) and by scipy's Rotation.as_euler(upper-case sequence); every angle
must agree to 1e-6 degrees (modulo 360 at ±180). Exit 77 (skipped) when scipy is missing.
"""
import subprocess
import sys

try:
    import numpy as np
    from scipy.spatial.transform import Rotation
except ImportError:
    print("scipy not installed (Debian: python3-scipy); skipping the oracle")
    sys.exit(77)

SEQS = "XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ".split()
rng = np.random.default_rng(20261213)
mats = list(Rotation.random(400, random_state=1234).as_matrix())
for seq in SEQS:
    proper = seq[0] == seq[2]
    for a2 in ([0.0, 1e-9, 1e-5, 0.5, 179.5, 180.0 - 1e-5, 180.0] if proper
               else [-90.0, -90.0 + 1e-9, -89.999, 89.999, 90.0 - 1e-9, 90.0]):
        a1, a3 = rng.uniform(-180, 180, 2)
        mats.append(Rotation.from_euler(seq, [a1, a2, a3], degrees=True).as_matrix())
for ang in [0, 90, -90, 180]:
    for ax in "xyz":
        mats.append(Rotation.from_euler(ax, ang, degrees=True).as_matrix())

text = "\n".join(" ".join(f"{v:.17g}" for v in m.reshape(9)) for m in mats) + "\n"
out = subprocess.run([sys.argv[1]], input=text, capture_output=True, text=True, check=True)
lines = out.stdout.split("\n")
failures = 0
checked = 0
import warnings
warnings.simplefilter("ignore")
for n, m in enumerate(mats):
    for k, seq in enumerate(SEQS):
        name, a1, a2, a3, lock = lines[n * 12 + k].split()
        assert name == seq
        ours = np.array([float(a1), float(a2), float(a3)])
        ref = Rotation.from_matrix(m).as_euler(seq, degrees=True)
        diff = (ours - ref + 180.0) % 360.0 - 180.0
        checked += 1
        if np.max(np.abs(diff)) > 1e-6:
            # at lock both must describe the same rotation with a3 = 0
            same = np.allclose(Rotation.from_euler(seq, ours, degrees=True).as_matrix(), m, atol=1e-9)
            if not (lock == "1" and same):
                failures += 1
                if failures < 10:
                    print(f"{seq}: romscope {ours} scipy {ref} (lock={lock})")
print(f"{checked} decompositions compared with scipy {__import__('scipy').__version__}: "
      f"{failures} mismatches")
sys.exit(1 if failures else 0)
