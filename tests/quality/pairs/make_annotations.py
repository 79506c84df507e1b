#!/usr/bin/env python3
"""Writes the annotations of the suite's real shapes (NAME.shape.json) and suite.json.

The labels are chosen by hand, per segment of the chosen annotator's segmentation, in
SHAPES below (names, VDR labels, salience). Two kinds of per-face override follow the
geometry and are computed here from the benchmark mesh, so they can be re-made:

  "top":    faces of the segment whose outward normal is within 45 degrees of up
            (n . up > 0.7, as the default chair's seat, engine/library/ShapeRecipe.cpp)
            become Infinite Restricted: the seat or table top must stay clear above.
  "inside": faces of the segment from which eight horizontal rays (cast from just in
            front of the face) all hit the mesh — the wall and bottom of a cavity —
            become Infinite Restricted: a cup or vase must keep its inside open.
  "salient-end": faces of the segment beyond a fraction of its extent along an axis are
            salient (a fish's head, when the benchmark segments the body as one part).

Usage: python3 make_annotations.py [SHARED_DATA_DIR]   (default ../../../../shared/data)
Only the standard library; run it again after changing SHAPES or PAIRS.
"""
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = sys.argv[1] if len(sys.argv) > 1 else os.path.normpath(os.path.join(HERE, "../../../../shared/data"))

INF = "inf"
def free(d=INF): return {"zone": "free", "distance": d}
def restricted(d=INF): return {"zone": "restricted", "distance": d}

# Sizes: the default library's labels are in metres for a 0.93 m chair, a 0.76 m table,
# a 0.11 m mug; a benchmark model's Finite Free distances scale with its height.
def scaled(metres, default_height, model_height): return round(metres * model_height / default_height, 4)

# name: mesh, seg (annotator), role, category, up as stored in the benchmark file (the
# suite reorients shapes whose up is not +y), segments {id: (name, vdr label for bases or
# salient flag for animals, override rule or None)}.
SHAPES = {}
PAIRS = []


def base(name, mesh_id, category, segments, annotator=0, up="+y"):
    SHAPES[name] = {"mesh": f"benchmark/{mesh_id}.off", "seg": f"benchmark/{mesh_id}_{annotator}.seg", "role": "base",
                    "category": category, "up": up, "segments": segments}


def animal(name, mesh_id, category, segments, salient, annotator=0, up="+y", rules=None):
    segs = {sid: (sname, sid in salient, (rules or {}).get(sid)) for sid, sname in segments.items()}
    SHAPES[name] = {"mesh": f"benchmark/{mesh_id}.off", "seg": f"benchmark/{mesh_id}_{annotator}.seg", "role": "animal",
                    "category": category, "up": up, "segments": segs}


# Chairs (default chair: 0.93 m, legs Finite Free 0.05): seat free with its upward faces
# Infinite Restricted, back and posts Infinite Free, legs Finite Free.
def chair_leg(height): return free(scaled(0.05, 0.93, height))
L = chair_leg(1.649)
base("chair-101", 101, "chair", {0: ("seat", free(), ("top",)), 1: ("leg-1", L, None), 2: ("leg-2", L, None),
                                 3: ("leg-3", L, None), 4: ("leg-4", L, None), 5: ("back", free(), None),
                                 6: ("back-post-1", free(), None), 7: ("back-post-2", free(), None)})
L = chair_leg(1.660)
base("chair-103", 103, "chair", {0: ("seat", free(), ("top",)), 1: ("back", free(), None),
                                 2: ("back-post-1", free(), None), 3: ("back-post-2", free(), None),
                                 4: ("leg-1", L, None), 5: ("leg-2", L, None), 6: ("leg-3", L, None), 7: ("leg-4", L, None)})
L = chair_leg(1.784)
base("chair-108", 108, "chair", {0: ("seat", free(), ("top",)), 1: ("back", free(), None),
                                 2: ("spindle-1", free(), None), 3: ("spindle-2", free(), None),
                                 4: ("spindle-3", free(), None), 5: ("spindle-4", free(), None),
                                 6: ("leg-1", L, None), 7: ("leg-2", L, None), 8: ("leg-3", L, None), 9: ("leg-4", L, None)})
L = chair_leg(1.640)
base("chair-110", 110, "chair", {0: ("seat", free(), ("top",)), 1: ("back-post-1", free(), None),
                                 2: ("back-post-2", free(), None), 3: ("spindle-1", free(), None),
                                 4: ("back", free(), None), 5: ("spindle-2", free(), None),
                                 6: ("leg-1", L, None), 7: ("leg-2", L, None), 8: ("leg-3", L, None), 9: ("leg-4", L, None)})

# Tables (default table: 0.76 m, legs Finite Free 0.05): top free with its upward faces
# Infinite Restricted (things are put on it).
def table_leg(height): return free(scaled(0.05, 0.76, height))
L = table_leg(0.976)
base("table-145", 145, "table", {0: ("top", free(), ("top",)), 1: ("leg-1", L, None), 2: ("leg-2", L, None),
                                 3: ("leg-3", L, None), 4: ("leg-4", L, None)})
L = table_leg(0.981)
base("table-146", 146, "table", {0: ("top", free(), ("top",)), 1: ("leg-1", L, None), 2: ("leg-2", L, None),
                                 3: ("leg-3", L, None), 4: ("leg-4", L, None)})
L = table_leg(0.732)
base("table-147", 147, "table", {0: ("top-edge", free(), ("top",)), 5: ("top-surface", restricted(), None),
                                 1: ("leg-1", L, None), 2: ("leg-2", L, None), 3: ("leg-3", L, None), 4: ("leg-4", L, None)})

# Cups (default mug: 0.11 m, body Finite Free 0.03, handle 0.01, inside Infinite
# Restricted); the inside found by the "inside" rule where the benchmark has no segment.
def mug(metres, height): return free(scaled(metres, 0.11, height))
base("cup-21", 21, "cup", {0: ("body", mug(0.03, 1.089), ("inside",)), 1: ("handle", mug(0.01, 1.089), None)})
base("cup-28", 28, "cup", {0: ("body", mug(0.03, 1.102), None), 1: ("handle", mug(0.01, 1.102), None),
                           2: ("bottom", mug(0.03, 1.102), None), 3: ("inside", restricted(), None)})
base("cup-30", 30, "cup", {0: ("bowl", mug(0.03, 1.446), ("inside",)), 1: ("foot", chair_leg(1.446), None),
                           2: ("stem", chair_leg(1.446), None)})

# Vases (default vase: 0.36 m, body Finite Free 0.05, inside Infinite Restricted): the
# mouth's upward faces and any cavity restricted; handles and knobs Finite Free.
def vase(height): return free(scaled(0.05, 0.36, height))
V = vase(1.943)
base("vase-361", 361, "vase", {0: ("body", V, ("inside",)), 1: ("knob-1", free(0.05), None), 2: ("handle-1", free(0.05), None),
                               3: ("handle-2", free(0.05), None), 4: ("ring-handle", free(0.05), None),
                               5: ("knob-2", free(0.05), None), 6: ("knob-3", free(0.05), None),
                               7: ("knob-4", free(0.05), None), 8: ("handle-3", free(0.05), None),
                               9: ("handle-4", free(0.05), None), 10: ("foot", V, None)})
V = vase(1.652)
base("vase-363", 363, "vase", {0: ("body", V, ("inside",)), 1: ("lip", V, ("top",)), 2: ("neck", V, ("inside",))})
V = vase(1.828)
base("vase-370", 370, "vase", {0: ("body", V, ("inside",)), 1: ("lip", V, ("top",)), 2: ("neck", V, ("inside",)),
                               3: ("foot", V, None)})
V = vase(1.339)
base("vase-368", 368, "vase", {0: ("body", V, None), 1: ("spout", restricted(0.05), None),
                               2: ("lid", V, ("top",)), 3: ("foot", V, None)})

# Animals: salient heads (Section 6.3), segments named after the benchmark's parts.
animal("fourleg-381", 381, "fourleg", {0: "body", 1: "horn-1", 2: "horn-2", 3: "ear-1", 4: "ear-2",
                                       5: "leg-front-1", 6: "leg-front-2", 7: "leg-hind-1", 8: "leg-hind-2", 9: "head"},
       salient={1, 2, 3, 4, 9})
animal("fourleg-385", 385, "fourleg", {0: "body", 1: "leg-front-1", 2: "leg-front-2", 3: "leg-hind-1", 4: "leg-hind-2",
                                       5: "tail", 6: "head", 7: "ear-1", 8: "ear-2", 9: "rump"},
       salient={6, 7, 8})
animal("fourleg-387", 387, "fourleg", {0: "body", 1: "leg-front-1", 2: "leg-front-2", 3: "leg-hind-1", 4: "leg-hind-2",
                                       5: "neck", 6: "head", 7: "ear-1", 8: "ear-2"},
       salient={6, 7, 8})
animal("fourleg-388", 388, "fourleg", {0: "body", 1: "leg-hind-1", 2: "tail", 3: "leg-hind-2", 4: "leg-front-1",
                                       5: "leg-front-2", 6: "ear-1", 7: "ear-2", 8: "snout", 9: "head", 10: "nub"},
       salient={6, 7, 8, 9})
animal("fourleg-390", 390, "fourleg", {0: "body", 1: "head", 2: "horn-1", 3: "horn-2", 4: "tail", 5: "leg-hind-1",
                                       6: "leg-hind-2", 7: "leg-front-1", 8: "leg-front-2", 9: "neck"},
       salient={1, 2, 3})
animal("teddy-161", 161, "teddy", {0: "body", 1: "leg-1", 2: "leg-2", 3: "arm-1", 4: "arm-2", 5: "head", 6: "ear-1", 7: "ear-2"},
       salient={5, 6, 7})
animal("teddy-163", 163, "teddy", {0: "body", 1: "ear-1", 2: "ear-2", 3: "arm-1", 4: "arm-2", 5: "leg-1", 6: "leg-2", 7: "head"},
       salient={1, 2, 7})
animal("teddy-165", 165, "teddy", {0: "body", 1: "head", 2: "ear-1", 3: "ear-2", 4: "arm-1", 5: "arm-2", 6: "leg-1", 7: "leg-2"},
       salient={1, 2, 3})
TENTACLES = {0: "mantle", **{k: f"tentacle-{k}" for k in range(1, 9)}}
animal("octopus-121", 121, "octopus", TENTACLES, salient={0}, up="-z")
animal("octopus-122", 122, "octopus", TENTACLES, salient={0}, up="-z")
animal("octopus-123", 123, "octopus", TENTACLES, salient={0}, up="+z")
# The benchmark's fish bodies are one segment: the front quarter (the head; the tail is +x)
# is salient.
FISH = {0: "body", 1: "dorsal-fin", 2: "pectoral-fin-1", 3: "pectoral-fin-2", 4: "tail"}
animal("fish-221", 221, "fish", FISH, salient=set(), up="+z", rules={0: ("salient-end", "x", "-", 0.25)})
animal("fish-222", 222, "fish", FISH, salient=set(), up="+z", rules={0: ("salient-end", "x", "-", 0.25)})
animal("bird-241", 241, "bird", {0: "body", 1: "wing-1", 2: "wing-2", 3: "head", 4: "tail"}, salient={3})
animal("bird-242", 242, "bird", {0: "body", 1: "wing-1", 2: "wing-2", 3: "tail", 4: "foot-1", 5: "foot-2", 6: "head"},
       salient={6})
animal("bird-245", 245, "bird", {0: "body", 1: "wing-1", 2: "wing-2", 3: "tail", 4: "head", 5: "foot-1", 6: "foot-2"},
       salient={4})

# A mix of families: chairs and tables with quadrupeds and teddies, an octopus table,
# cups with octopuses and a fish, vases with fish and birds.
PAIRS = [
    ["chair-101", "fourleg-387"], ["chair-103", "fourleg-385"], ["chair-108", "fourleg-390"],
    ["chair-110", "teddy-161"], ["chair-103", "teddy-163"],
    ["table-145", "fourleg-388"], ["table-146", "fourleg-381"], ["table-147", "teddy-165"],
    ["table-145", "octopus-123"],
    ["cup-21", "octopus-121"], ["cup-28", "octopus-122"], ["cup-30", "fish-221"],
    ["vase-370", "fish-222"], ["vase-363", "bird-241"], ["vase-361", "bird-242"], ["vase-368", "bird-245"],
]


def load_off(path):
    t = open(path).read().split()
    nv, nf = int(t[1]), int(t[2])
    i = 4
    v = [(float(t[i + 3 * k]), float(t[i + 3 * k + 1]), float(t[i + 3 * k + 2])) for k in range(nv)]
    i += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(t[i])
        idx = [int(x) for x in t[i + 1:i + 1 + n]]
        for k in range(1, n - 1):  # fan, as the project's OFF reader does
            faces.append((idx[0], idx[k], idx[k + 1]))
        i += 1 + n
    return v, faces


def sub(a, b): return (a[0] - b[0], a[1] - b[1], a[2] - b[2])
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
def dot(a, b): return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


class Mesh:
    def __init__(self, v, faces):
        self.v, self.f = v, faces
        self.n, self.c, self.area = [], [], []
        vol = 0.0
        for a, b, c in faces:
            pa, pb, pc = v[a], v[b], v[c]
            n = cross(sub(pb, pa), sub(pc, pa))
            length = math.sqrt(dot(n, n))
            self.area.append(0.5 * length)
            self.n.append(tuple(x / length for x in n) if length > 0 else (0.0, 0.0, 0.0))
            self.c.append(tuple((pa[k] + pb[k] + pc[k]) / 3 for k in range(3)))
            vol += dot(pa, cross(pb, pc)) / 6
        if vol < 0:  # inward: the loader flips a closed inward mesh, so do the normals
            self.n = [tuple(-x for x in n) for n in self.n]
        lo = [min(p[k] for p in v) for k in range(3)]
        hi = [max(p[k] for p in v) for k in range(3)]
        self.lo, self.hi = lo, hi
        self.diag = math.sqrt(sum((hi[k] - lo[k]) ** 2 for k in range(3)))
        self._grid()

    def _grid(self, cells=40):
        self.cell = max(self.hi[k] - self.lo[k] for k in range(3)) / cells
        self.grid = {}
        for fi, (a, b, c) in enumerate(self.f):
            ps = (self.v[a], self.v[b], self.v[c])
            lo = [int((min(p[k] for p in ps) - self.lo[k]) / self.cell) for k in range(3)]
            hi = [int((max(p[k] for p in ps) - self.lo[k]) / self.cell) for k in range(3)]
            for x in range(lo[0], hi[0] + 1):
                for y in range(lo[1], hi[1] + 1):
                    for z in range(lo[2], hi[2] + 1):
                        self.grid.setdefault((x, y, z), []).append(fi)

    def hits(self, o, d, skip):
        """True when the ray o + t d (t > 0) hits a face other than `skip` (grid walk)."""
        t, step = 0.0, self.cell * 0.5
        tested = set([skip])
        limit = 2 * self.diag
        while t < limit:
            p = tuple(o[k] + t * d[k] for k in range(3))
            if any(p[k] < self.lo[k] - self.cell or p[k] > self.hi[k] + self.cell for k in range(3)):
                return False
            key = tuple(int((p[k] - self.lo[k]) / self.cell) for k in range(3))
            for fi in self.grid.get(key, ()):
                if fi in tested:
                    continue
                tested.add(fi)
                if self._intersect(o, d, fi):
                    return True
            t += step
        return False

    def _intersect(self, o, d, fi):
        a, b, c = (self.v[i] for i in self.f[fi])
        e1, e2 = sub(b, a), sub(c, a)
        p = cross(d, e2)
        det = dot(e1, p)
        if abs(det) < 1e-14:
            return False
        s = sub(o, a)
        u = dot(s, p) / det
        if u < 0 or u > 1:
            return False
        q = cross(s, e1)
        w = dot(d, q) / det
        if w < 0 or u + w > 1:
            return False
        return dot(e2, q) / det > 1e-9


def up_vector(up):
    axis = "xyz".index(up[1])
    vec = [0.0, 0.0, 0.0]
    vec[axis] = 1.0 if up[0] == "+" else -1.0
    return tuple(vec)


def horizontal_directions(up, count=8):
    u = up_vector(up)
    a = (1.0, 0.0, 0.0) if abs(u[0]) < 0.5 else (0.0, 0.0, 1.0)
    e1 = cross(u, a)
    e1 = tuple(x / math.sqrt(dot(e1, e1)) for x in e1)
    e2 = cross(u, e1)
    return [tuple(math.cos(2 * math.pi * k / count) * e1[i] + math.sin(2 * math.pi * k / count) * e2[i] for i in range(3))
            for k in range(count)]


def overrides_for(mesh, seg, sid, rule, up):
    out = {}
    kind = rule[0]
    faces = [f for f in range(len(mesh.f)) if seg[f] == sid and mesh.area[f] > 0]
    if kind == "top":
        u = up_vector(up)
        for f in faces:
            if dot(mesh.n[f], u) > 0.7:
                out[f] = {"vdr": restricted()}
    elif kind == "inside":
        dirs = horizontal_directions(up)
        eps = 1e-4 * mesh.diag
        for f in faces:
            o = tuple(mesh.c[f][k] + eps * mesh.n[f][k] for k in range(3))
            if all(mesh.hits(o, d, f) for d in dirs):
                out[f] = {"vdr": restricted()}
    elif kind == "salient-end":
        _, axis, side, fraction = rule
        k = "xyz".index(axis)
        lo = min(mesh.c[f][k] for f in faces)
        hi = max(mesh.c[f][k] for f in faces)
        for f in faces:
            x = (mesh.c[f][k] - lo) / (hi - lo)
            if (side == "-" and x < fraction) or (side == "+" and x > 1 - fraction):
                out[f] = {"salient": True}
    else:
        raise ValueError("unknown rule " + kind)
    return out


def write_shape(name, spec):
    v, faces = load_off(os.path.join(DATA, spec["mesh"]))
    seg = [int(x) for x in open(os.path.join(DATA, spec["seg"])).read().split()]
    assert len(seg) == len(faces), name + ": segmentation does not match the mesh"
    mesh = Mesh(v, faces)
    segments, overrides = {}, {}
    for sid, (sname, label, rule) in sorted(spec["segments"].items()):
        entry = {"name": sname}
        if spec["role"] == "base":
            entry["vdr"] = label
        else:
            entry["salient"] = bool(label)
        segments[str(sid)] = entry
        if rule:
            overrides.update(overrides_for(mesh, seg, sid, rule, spec["up"]))
    doc = {
        "format": "zoomorph-shape", "version": 1, "name": name, "role": spec["role"],
        "category": spec["category"], "tags": ["benchmark", "quality-suite"],
        "up": spec["up"],
        "segments": segments,
    }
    text = json.dumps(doc, indent=1)
    if overrides:  # one override a line: thousands of them stay readable and diffable
        lines = ",\n".join(f'  "{f}": ' + json.dumps(overrides[f], separators=(",", ":")) for f in sorted(overrides))
        text = text[:-2] + ',\n "faceOverrides": {\n' + lines + "\n }\n}"
    json.loads(text)  # well-formed
    with open(os.path.join(HERE, name + ".shape.json"), "w") as out:
        out.write(text + "\n")
    return len(overrides)


def main():
    suite = {"format": "zoomorph-quality-suite", "version": 1, "shapes": {}, "pairs": PAIRS}
    for name, spec in SHAPES.items():
        n = write_shape(name, spec)
        entry = {"mesh": spec["mesh"], "seg": spec["seg"], "role": spec["role"]}
        if spec["up"] != "+y":  # the suite makes it upright (zoomorph reorient --up)
            entry["up"] = spec["up"]
        suite["shapes"][name] = entry
        print(f"{name}: {len(spec['segments'])} segments, {n} face overrides")
    with open(os.path.join(HERE, "suite.json"), "w") as out:
        json.dump(suite, out, indent=1)
        out.write("\n")


if __name__ == "__main__":
    main()
