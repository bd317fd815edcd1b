#!/usr/bin/env python3
"""Convert an AMAT GRAM mean-profile table to the project's 5-column format.

Source tables (athulpg007/AMAT, folder atmdata/) already have the columns
    altitude (m), T (K), P (N/m^2), rho (kg/m^3), speed of sound (m/s)
in that order, tab separated, CRLF line endings, one '#' header line.
Titan's rows are in descending altitude.

This script
  * reads the source table (CRLF or LF),
  * sorts rows by ascending altitude,
  * optionally thins rows (keeps whole source rows; values are copied as the
    original text tokens, never re-rounded, interpolated or smoothed),
  * writes a '#' header identical to data/atmospheres/mars-gram-avg.dat and
    one tab-separated row per altitude, LF line endings.

If a source ever lacks the speed-of-sound column, pass --gamma and --gas-r
and it is computed as sqrt(gamma * R * T) (not needed for Venus/Titan: both
AMAT tables carry it).

Usage:
  python3 convert_gram.py SRC DST [--keep RULE ...] [--gamma G --gas-r R]

RULE is "lo:hi:step" in metres: keep rows with lo <= z <= hi whose altitude
is a multiple of step (step 0 = keep every source row in that range).
With no --keep, every row is kept.

Commands used for the vendored files:
  python3 convert_gram.py venus-gram-avg.dat ../atmospheres/venus-gram-avg.dat
  python3 convert_gram.py titan-gram-avg.dat ../atmospheres/titan-gram-avg.dat \
      --keep 0:200000:0 --keep 200000:1000000:10000 --keep 1000000:2200000:50000
"""
import argparse
import math

HEADER = "#H, m\tT, K\tP, Nm2\t\trho, kg m3\ta, m/s"


def parse_rule(s):
    lo, hi, step = (int(float(x)) for x in s.split(":"))
    return lo, hi, step


def keep_row(z, rules):
    if not rules:
        return True
    for lo, hi, step in rules:
        if lo <= z <= hi and (step == 0 or round(z) % step == 0):
            return True
    return False


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("src")
    ap.add_argument("dst")
    ap.add_argument("--keep", action="append", type=parse_rule, default=[])
    ap.add_argument("--gamma", type=float)
    ap.add_argument("--gas-r", type=float)
    args = ap.parse_args()

    rows = []
    with open(args.src, newline="") as fh:
        for line in fh.read().splitlines():
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            tok = line.split()
            if len(tok) == 4:
                if args.gamma is None or args.gas_r is None:
                    raise SystemExit("4-column source: need --gamma and --gas-r")
                a = math.sqrt(args.gamma * args.gas_r * float(tok[1]))
                tok.append("%.2f" % a)
            if len(tok) != 5:
                raise SystemExit("unexpected row: %r" % line)
            rows.append((float(tok[0]), tok))

    rows.sort(key=lambda r: r[0])
    zs = [z for z, _ in rows]
    if len(set(zs)) != len(zs):
        raise SystemExit("duplicate altitudes in source")

    out = [HEADER]
    for z, tok in rows:
        if keep_row(z, args.keep):
            out.append("\t".join(tok))
    with open(args.dst, "w", newline="\n") as fh:
        fh.write("\n".join(out) + "\n")
    print("%s: %d of %d rows" % (args.dst, len(out) - 1, len(rows)))


if __name__ == "__main__":
    main()
