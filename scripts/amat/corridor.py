"""AMAT's aerocapture corridor on EDLA's inputs and world, beside `edla corridor`.

Run by scripts/amat/corridor.sh (which makes the scratch virtual environment with the pinned
`amat` package and exports EDLA's atmosphere). AMAT (Girija et al., github.com/athulpg007/AMAT,
PyPI `amat` 2.3.0) is set to EDLA's world: the planet's radius and μ, no J2/J3, no rotation
(AMAT 2.3.0's corridor ignores it; EDLA flies model = "non-rotating"), and EDLA's atmosphere as a
table (altitude m, T, p, ρ). Prints one JSON line: AMAT's limits, its time.

usage: python corridor.py PLANET RADIUS_M MU ATM.dat MASS_KG BETA LD AREA_M2 RN_M H0_KM V0_KM_S
       APOAPSIS_KM STEEP_DEG SHALLOW_DEG [BETA_RATIO]
"""
import json
import sys
import time

from AMAT.planet import Planet
from AMAT.vehicle import Vehicle


def main():
    a = sys.argv[1:]
    planet_id = a[0].upper()
    radius_m, mu = float(a[1]), float(a[2])
    atm = a[3]
    mass, beta, ld, area, rn = map(float, a[4:9])
    h0_km, v0_km_s, apo_km, steep, shallow = map(float, a[9:14])
    beta_ratio = float(a[14]) if len(a) > 14 else None

    p = Planet(planet_id)
    p.RP, p.GM = radius_m, mu
    p.J2, p.J3, p.OMEGA = 0.0, 0.0, 0.0
    # The exit is the entry interface (EDLA's skip-out altitude); 1 mm above it, because AMAT
    # classifies a pass as exited at the first sample with h > h_skip, and its start, rounded
    # through r = R + h and back, can come out above h0 (then the pass is empty).
    p.h_skip = h0_km * 1e3 + 1e-3
    # Planet() derives its reference speed and time from its own R and μ: again from EDLA's.
    p.Vref = (p.GM / p.RP) ** 0.5
    p.tau = p.RP / p.Vref
    p.OMEGAbar = p.OMEGA * p.tau
    p.loadAtmosphereModel(atm, 0, 1, 2, 3, heightInKmFlag=False)

    v = Vehicle("edla", mass, beta, 0.0 if beta_ratio else ld, area, 0.0, rn, p)
    v.setInitialState(h0_km, 0.0, 0.0, v0_km_s, 0.0, -10.0, 0.0, 0.0)
    v.setSolverParams(1e-10)
    # AMAT 2.3.0's Titan radiative heating returns an array of another length than the pass
    # (its propagation then fails in cumtrapz); the heating plays no part in the corridor's
    # bisection, so the radiative term is set to zero for every planet.
    v.qStagRadiative = lambda r, vel: r * 0.0
    t0 = time.perf_counter()
    if beta_ratio:
        v.setDragModulationVehicleParams(beta, beta_ratio)
        over, f1 = v.findOverShootLimitD(2400.0, 0.1, steep, shallow, 1e-6, apo_km)
        under, f2 = v.findUnderShootLimitD(2400.0, 0.1, steep, shallow, 1e-6, apo_km)
    else:
        over, f1 = v.findOverShootLimit(2400.0, 0.1, steep, shallow, 1e-6, apo_km)
        under, f2 = v.findUnderShootLimit(2400.0, 0.1, steep, shallow, 1e-6, apo_km)
    print(json.dumps({
        "overshoot_flight_path_deg": over if f1 == 1.0 else None,
        "undershoot_flight_path_deg": under if f2 == 1.0 else None,
        "time_s": time.perf_counter() - t0,
    }))


if __name__ == "__main__":
    main()
