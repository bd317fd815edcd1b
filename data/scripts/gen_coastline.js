#!/usr/bin/env node
// Generate data/coastline/land-110m.txt from world-atlas@2 (land-110m.json), or with the
// argument 50m the 1:50m outlines (land-50m.json) that scripts/pack_coastline.py packs into
// data/coastline/land-50m.bin.
//
// Setup (scratch folder, outside the repository):
//   mkdir -p /tmp/data-work/js && cd /tmp/data-work/js
//   npm init -y && npm install world-atlas@2.0.2 topojson-client@3.1.0
//   node /path/to/data/scripts/gen_coastline.js > /path/to/data/coastline/land-110m.txt
//   node /path/to/data/scripts/gen_coastline.js 50m > /tmp/land-50m.txt
//   (run from /tmp/data-work/js: packages are resolved from the current directory)
//
// Output format (plain text, '#' comment lines at the top):
//   ring N        an exterior ring of a land polygon, followed by N lines
//   hole N        a hole (interior ring) of the polygon whose exterior ring
//                 precedes it, followed by N lines
//   lon lat       degrees, WGS84 lon/lat, 2 decimals
// Rings are closed as in GeoJSON (last point == first point), as decoded;
// consecutive points that are identical after rounding to 2 decimals are
// dropped (the closing point is kept).
// Winding: as decoded by topojson-client (GeoJSON from world-atlas is not
// guaranteed to follow RFC 7946 winding; do not rely on it).

const path = require("path");
// Resolve packages from the current directory (the scratch npm folder),
// not from this script's location.
const req = require("module").createRequire(path.join(process.cwd(), "noop.js"));
const topojson = req("topojson-client");

const pkgDir = path.dirname(req.resolve("world-atlas/package.json"));
const pkg = req(path.join(pkgDir, "package.json"));
const scale = process.argv[2] || "110m";
if (scale !== "110m" && scale !== "50m") throw new Error("scale: 110m or 50m, not " + scale);
const topo = req(path.join(pkgDir, "land-" + scale + ".json"));
const tcVersion = req("topojson-client/package.json").version;

const geo = topojson.feature(topo, topo.objects.land);
const features = geo.type === "FeatureCollection" ? geo.features : [geo];

const polygons = [];
for (const f of features) {
  const g = f.geometry;
  if (!g) continue;
  if (g.type === "Polygon") polygons.push(g.coordinates);
  else if (g.type === "MultiPolygon") for (const p of g.coordinates) polygons.push(p);
  else throw new Error("unexpected geometry " + g.type);
}

const fmt = (v) => {
  const s = v.toFixed(2);
  return s === "-0.00" ? "0.00" : s;
};

function roundRing(ring) {
  const out = [];
  for (const [lon, lat] of ring) {
    const p = fmt(lon) + " " + fmt(lat);
    if (out.length && out[out.length - 1] === p) continue;
    out.push(p);
  }
  return out;
}

const lines = [];
let nRings = 0, nHoles = 0, nPts = 0;
for (const poly of polygons) {
  poly.forEach((ring, i) => {
    const pts = roundRing(ring);
    if (pts.length < 4) return; // degenerate after rounding
    lines.push((i === 0 ? "ring " : "hole ") + pts.length);
    for (const p of pts) lines.push(p);
    if (i === 0) nRings++; else nHoles++;
    nPts += pts.length;
  });
}

const header = [
  "# Land outlines, Natural Earth 1:" + scale + " land (public domain), via world-atlas " +
    pkg.version + " land-" + scale + ".json (ISC), decoded with topojson-client " + tcVersion + ".",
  "# Format: 'ring N' (exterior) or 'hole N' (interior ring of the preceding exterior), then N lines 'lon lat' in degrees.",
  "# " + nRings + " rings, " + nHoles + " holes, " + nPts + " points.",
];
process.stdout.write(header.concat(lines).join("\n") + "\n");
process.stderr.write(`polygons ${polygons.length}, rings ${nRings}, holes ${nHoles}, points ${nPts}\n`);
