#!/usr/bin/env python3
"""Generate data/atmospheres/us76-upper.dat and us76-reference.dat.

Implementation used: pyatmos 1.2.7 (PyPI), function coesa76 (U.S. Standard
Atmosphere 1976, 0-1000 km).  Cross-check for the layer bases: fluids 1.3.1
(PyPI), fluids.atmosphere.ATMOSPHERE_1976.

Setup (scratch venv, outside the repository):
  python3 -m venv /tmp/data-work/venv
  /tmp/data-work/venv/bin/pip install pyatmos==1.2.7 fluids==1.3.1
  ENABLE_IERS_LOAD=false /tmp/data-work/venv/bin/python gen_us76.py OUTDIR

ENABLE_IERS_LOAD=false stops pyatmos from downloading an Earth-orientation
file from the network at import time (not needed for coesa76).

Notes on pyatmos (read from its source):
  * above 86 km the temperature follows the standard's closed-form T(Z);
    pressure and density are exp(4th-order polynomial in Z) fits per
    altitude band (the coefficients tabulated on braeunig.us), not the
    standard's full diffusive-equilibrium integration.  Deviations from the
    published tables are checked below (all < 1e-3 relative).
  * exactly at Z = 86 km pyatmos takes its lower-atmosphere branch, whose
    "T" is the molecular-scale temperature (186.946 K) and whose geometric ->
    geopotential conversion uses r0 = 6371.0008 km instead of the standard's
    6356.766 km.  The 86 km row is therefore evaluated on the upper branch
    (at the next float above 86.0 km), which gives the kinetic 186.8673 K,
    continuous with the rows above it.
  * for the layer bases we call coesa76 with alt_type='geopotential', so the
    r0 issue does not enter; the geometric altitude written is the
    standard's Z = r0*H/(r0-H), r0 = 6356.766 km.
"""
import math
import os
import sys

os.environ.setdefault("ENABLE_IERS_LOAD", "false")

import warnings

warnings.filterwarnings("ignore")

import numpy as np  # noqa: E402
import pyatmos  # noqa: E402
from pyatmos import coesa76  # noqa: E402

R0_STD_KM = 6356.766
GAMMA = 1.4
R_AIR = 287.05287  # J/(kg K), nominal; used only for the speed-of-sound column
HEADER = "#H, m\tT, K\tP, Nm2\t\trho, kg m3\ta, m/s"

# Published values, NOAA-S/T 76-1562 (U.S. Standard Atmosphere, 1976) tables.
PUBLISHED = {
    86: dict(T=186.87, P=0.37338, rho=6.958e-6),
    100: dict(T=195.08, P=3.2011e-2, rho=5.604e-7),
    120: dict(T=360.00, P=2.5382e-3, rho=2.222e-8),
    150: dict(T=634.39, P=4.5422e-4, rho=2.076e-9),
    200: dict(T=854.56, rho=2.541e-10),
    500: dict(rho=5.215e-13),
    1000: dict(rho=3.561e-15),
}


def upper_altitudes_km():
    z = list(range(86, 130, 1))      # 86..129 step 1
    z += list(range(130, 200, 2))    # 130..198 step 2
    z += list(range(200, 500, 10))   # 200..490 step 10
    z += list(range(500, 1001, 50))  # 500..1000 step 50
    return z


def eval_upper(z_km):
    """pyatmos coesa76 at geometric z_km, using the >86 km branch at 86."""
    zq = np.nextafter(86.0, np.inf) if z_km == 86 else float(z_km)
    r = coesa76([zq], alt_type="geometric")
    return float(r.T[0]), float(r.P[0]), float(r.rho[0])


def fmt_row(z_m, T, P, rho, extra=None):
    a = math.sqrt(GAMMA * R_AIR * T)
    cols = ["%d" % z_m, "%.3f" % T, "%.5E" % P, "%.5E" % rho]
    if extra is None:
        cols.append("%.2f" % a)
    else:
        cols.append(extra)
    return "\t".join(cols)


def write_upper(outdir):
    lines = [
        HEADER,
        "# U.S. Standard Atmosphere 1976, geometric altitude 86-1000 km; generated with "
        "pyatmos %s coesa76 (data/scripts/gen_us76.py). Speed of sound = "
        "sqrt(1.4*287.05287*T): nominal only above 86 km." % pyatmos_version(),
    ]
    for z in upper_altitudes_km():
        T, P, rho = eval_upper(z)
        lines.append(fmt_row(z * 1000, T, P, rho))
    path = os.path.join(outdir, "us76-upper.dat")
    with open(path, "w", newline="\n") as fh:
        fh.write("\n".join(lines) + "\n")
    return path


def check_published():
    print("deviation of pyatmos coesa76 from NOAA-S/T 76-1562 (relative):")
    worst = 0.0
    for z, ref in PUBLISHED.items():
        T, P, rho = eval_upper(z)
        got = dict(T=T, P=P, rho=rho)
        parts = []
        for k in ("T", "P", "rho"):
            if k in ref:
                d = got[k] / ref[k] - 1.0
                worst = max(worst, abs(d))
                parts.append("%s %.6g vs %.6g (%+.2e)" % (k, got[k], ref[k], d))
        print("  %4d km: %s" % (z, "; ".join(parts)))
    print("  worst |deviation| = %.2e" % worst)
    return worst


def layer_bases():
    from fluids.atmosphere import ATMOSPHERE_1976

    rows = []
    print("layer bases, pyatmos vs fluids (relative):")
    for H in (0, 11, 20, 32, 47, 51, 71):
        Z_km = R0_STD_KM * H / (R0_STD_KM - H)
        a = coesa76([float(H)], alt_type="geopotential")
        T, P, rho = float(a.T[0]), float(a.P[0]), float(a.rho[0])
        f = ATMOSPHERE_1976(Z_km * 1000.0)
        dev = max(abs(T / f.T - 1), abs(P / f.P - 1), abs(rho / f.rho - 1))
        print("  H=%2d km Z=%.4f km: T %.3f P %.6g rho %.6g | max dev %.1e"
              % (H, Z_km, T, P, rho, dev))
        if dev > 1e-4:
            raise SystemExit("pyatmos and fluids disagree at H=%d km" % H)
        rows.append((Z_km * 1000.0, T, P, rho))
    return rows


def write_reference(outdir):
    lines = [
        "#Z, m\tT, K\tP, Nm2\t\trho, kg m3\tsource",
        "# U.S. Standard Atmosphere 1976 check points. layer-model: layer bases "
        "(geopotential 0,11,20,32,47,51,71 km -> geometric Z = r0*H/(r0-H), "
        "r0 = 6356.766 km) computed from the standard's layer definition "
        "(pyatmos %s, cross-checked with fluids %s to < 1e-4). "
        "NOAA-S/T-76-1562: values quoted from the published tables "
        "(to the digits quoted)." % (pyatmos_version(), fluids_version()),
    ]
    for Z, T, P, rho in layer_bases():
        lines.append("%.3f\t%.3f\t%.6E\t%.6E\tlayer-model" % (Z, T, P, rho))
    for z in (86, 100, 120, 150):
        ref = PUBLISHED[z]
        lines.append("%d\t%.2f\t%.4E\t%.3E\tNOAA-S/T-76-1562"
                     % (z * 1000, ref["T"], ref["P"], ref["rho"]))
    path = os.path.join(outdir, "us76-reference.dat")
    with open(path, "w", newline="\n") as fh:
        fh.write("\n".join(lines) + "\n")
    return path


def pyatmos_version():
    from importlib.metadata import version

    return version("pyatmos")


def fluids_version():
    from importlib.metadata import version

    return version("fluids")


def main():
    outdir = sys.argv[1] if len(sys.argv) > 1 else "."
    worst = check_published()
    if worst > 1e-3:
        raise SystemExit("pyatmos deviates from the published tables by > 1e-3")
    print(write_upper(outdir))
    print(write_reference(outdir))


if __name__ == "__main__":
    main()
