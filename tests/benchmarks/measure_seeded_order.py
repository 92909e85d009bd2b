#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Measures whether relaxation keeps a designer's seeded order (issue 15, item 4), as
# docs/placement.md § "Seeds a designer placed" reports it (a development tool, not run by ctest;
# it needs ../shared/tools/callipack-measure and python3-opencv):
#
#   /usr/bin/python3 tests/benchmarks/measure_seeded_order.py build/bin/callipack-cli OUT_DIR ["text" …]
#
# SUBDIVIDE_PARAMS="keepOrder=false" measures the relaxation free to reorder (the reference).
#
# For each of the 20 shared silhouettes: the automatic placement's seeds (subdivide, iterations=0)
# are taken as the places a designer would use, re-assigned to the letters in rows (grouped by
# height, each row left to right) and moved by up to ±0.25 of a letter's width and height
# (a hand's imprecision, fixed random seed). Then subdivide with the default relaxation and pack
# with those seeds. Figures: consecutive letters of a word in one row whose subregions touch (from
# the label image; grown = before relaxation), the reading score of the seeds before and after relaxation, and of the packed glyphs
# (callipack-measure's reading, from the SVG alone).
import sys, os, json, glob, random, subprocess, statistics as st
import cv2
import numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../shared/tools"))
import callipack_measure as cm

cli = sys.argv[1]
out = sys.argv[2]
texts = sys.argv[3:] or ["da vinci code"]
os.makedirs(out, exist_ok=True)
silhouettes = sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                            "../../../shared/data/silhouettes/*.png")))


extra = []
for p in os.environ.get("SUBDIVIDE_PARAMS", "").split():
    extra += ["--param", p]


def run(args):
    if args[0] == "subdivide" and "iterations=0" not in args:
        args = args + extra
    elif args[0] == "pack":
        args = args + [a if a == "--param" else "subdivide." + a for a in extra]
    r = subprocess.run([cli] + args, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(r.stderr.strip()[:200])
    return r


def boxes_of(seeds):
    # A letter's box at its seed as the subdivider judges it: about 0.55 × 0.7 em at scale × 100 px.
    return [(s["x"] - 27 * s["scale"], s["y"] - 35 * s["scale"], s["x"] + 27 * s["scale"], s["y"] + 35 * s["scale"],
             s["x"], s["y"]) for s in seeds]


def reading(boxes):
    k = cm.reading_steps(boxes)
    return (k.count("right") + k.count("return") + 0.5 * k.count("down")) / len(k) if k else 1.0


def in_rows(seeds, rng):
    h = st.median(70 * s["scale"] for s in seeds)
    pts = sorted(seeds, key=lambda s: s["y"])
    rows, row = [], []
    for s in pts:
        if row and s["y"] - row[0]["y"] > 0.6 * h:
            rows.append(row); row = []
        row.append(s)
    rows.append(row)
    placed = [dict(s, row=k) for k, r in enumerate(rows) for s in sorted(r, key=lambda s: s["x"])]
    for s in placed:
        s["x"] += rng.uniform(-0.25, 0.25) * 55 * s["scale"]
        s["y"] += rng.uniform(-0.25, 0.25) * 70 * s["scale"]
    return placed


def adjacent_share(labels_png, words, rows):
    lab = cv2.imread(labels_png, cv2.IMREAD_UNCHANGED).astype(np.int32)
    pairs = set()
    for a, b in ((lab[:, :-1], lab[:, 1:]), (lab[:-1, :], lab[1:, :])):
        m = (a > 0) & (b > 0) & (np.abs(a - b) == 1)
        for x, y in zip(a[m].tolist(), b[m].tolist()):
            pairs.add(min(x, y))
    # Consecutive letters of a word in one row (a word the rows break is read across the break).
    wanted = [i for i in range(len(words) - 1) if words[i] == words[i + 1] and rows[i] == rows[i + 1]]
    missing = [i for i in wanted if (i + 1) not in pairs]
    return (len(wanted) - len(missing)) / len(wanted) if wanted else 1.0, missing


for text in texts:
    letters = [c for c in text if not c.isspace()]
    words, w = [], 0
    for i, c in enumerate(text):
        if c.isspace():
            if i and not text[i - 1].isspace():
                w += 1
            continue
        words.append(w)
    rows = []
    rng = random.Random(15)
    for png in silhouettes:
        case = os.path.basename(png)[:-4]
        base = os.path.join(out, case)
        try:
            run(["subdivide", "--container", png, "--text", text, "--param", "iterations=0",
                 "--out", base + "-auto.svg", "--seeds-out", base + "-auto.json"])
            seeds = in_rows(json.load(open(base + "-auto.json")), rng)
            json.dump([{k: v for k, v in s.items() if k != "row"} for s in seeds], open(base + "-rows.json", "w"))
            run(["subdivide", "--container", png, "--text", text, "--seeds", base + "-rows.json", "--param", "iterations=0",
                 "--out", base + "-grown.svg", "--labels", base + "-grown.png"])
            run(["subdivide", "--container", png, "--text", text, "--seeds", base + "-rows.json",
                 "--out", base + "-regions.svg", "--labels", base + "-labels.png", "--seeds-out", base + "-final.json"])
            final = json.load(open(base + "-final.json"))
            run(["pack", "--container", png, "--text", text, "--seeds", base + "-rows.json", "--judge", "none",
                 "--out", base + "-pack.svg"])
        except RuntimeError as e:
            rows.append({"case": case, "error": str(e)}); continue
        row_of = [s["row"] for s in seeds]
        share, missing = adjacent_share(base + "-labels.png", words, row_of)
        grown, _ = adjacent_share(base + "-grown.png", words, row_of)
        rows.append({"case": case, "adjacent_grown": grown, "adjacent": share, "apart": missing,
                     "reading_seeds": round(reading(boxes_of(seeds)), 3),
                     "reading_relaxed": round(reading(boxes_of(final)), 3),
                     "reading_packed": round(cm.reading_figures(base + "-pack.svg")["reading"], 3)})
        print(json.dumps(rows[-1]), flush=True)
    ok = [r for r in rows if "error" not in r]
    print(json.dumps({"text": text, "cases": len(rows), "failed": len(rows) - len(ok),
                      "adjacent_grown_mean": round(st.mean(r["adjacent_grown"] for r in ok), 3),
                      "adjacent_mean": round(st.mean(r["adjacent"] for r in ok), 3),
                      "adjacent_all": sum(r["adjacent"] == 1.0 for r in ok),
                      "reading_seeds_mean": round(st.mean(r["reading_seeds"] for r in ok), 3),
                      "reading_relaxed_mean": round(st.mean(r["reading_relaxed"] for r in ok), 3),
                      "reading_packed_mean": round(st.mean(r["reading_packed"] for r in ok), 3),
                      "errors": [r for r in rows if "error" in r][:2]}))
