#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Measures texts in other scripts over the shared silhouettes, as docs/placement.md § Scripts reports
# them (a development tool, not run by ctest; it needs ../shared/tools/callipack-measure):
#
#   /usr/bin/python3 tests/benchmarks/measure_scripts.py build/bin/callipack-cli OUT_DIR [hebrew|arabic|cjk-rows|cjk-columns …]
#
# Scripts over the 20 shared silhouettes: pack each text, measure coverage/outside/overlap
# (callipack-measure pack --no-ocr) and reading (mirrored for RTL; for columns the boxes are
# turned a quarter turn, (x, y) -> (y, -x), so a column read top to bottom, right to left, is a
# line read left to right; for a right-to-left text holding a number or a Latin word, each step
# judged the way the eye goes: right between two left-to-right letters, left otherwise).
import sys, os, json, glob, subprocess, statistics as st
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../shared/tools"))
import callipack_measure as cm
cli = sys.argv[1]; out = sys.argv[2]
cases = [("hebrew", "שלום עולם", ["--fonts", "DejaVu Sans"], "rtl"),
         ("arabic", "سلام عليكم", ["--fonts", "DejaVu Sans"], "rtl"),
         ("cjk-rows", "鳥鳥鳥 山水花", ["--fonts", "WenQuanYi Micro Hei"], "ltr"),
         ("cjk-columns", "鳥鳥鳥 山水花", ["--fonts", "WenQuanYi Micro Hei", "--columns"], "columns"),
         ("cjk-sentence", "「春の海」ひねもす、のたりのたりかな。", ["--fonts", "WenQuanYi Micro Hei"], "ltr"),
         ("cjk-sentence-columns", "「春の海」ひねもす、のたりのたりかな。", ["--fonts", "WenQuanYi Micro Hei", "--columns"], "columns"),
         ("chinese-sentence", "（中文）测试，句子。好吗？", ["--fonts", "WenQuanYi Micro Hei"], "ltr"),
         ("hebrew-number", "שנת 2007", ["--fonts", "DejaVu Sans"], "bidi"),
         ("hebrew-english", "שלום world עולם", ["--fonts", "DejaVu Sans"], "bidi")]
only = sys.argv[3:]
NO_START = set("、。，．・：；？！」』）〕】〉》ー")
NO_END = set("「『（〔【〈《")
os.makedirs(out, exist_ok=True)
for name, text, extra, mode in cases:
    if only and name not in only: continue
    rows = []
    for png in sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../shared/data/silhouettes/*.png"))):
        case = os.path.basename(png)[:-4]
        svg = os.path.join(out, f"{name}-{case}.svg")
        r = subprocess.run([cli, "pack", "--container", png, "--text", text, "--judge", "none", "--out", svg] + extra,
                           capture_output=True, text=True)
        if r.returncode != 0:
            rows.append({"case": case, "error": r.stderr.strip()[:120]}); continue
        fig = cm.packing_figures(png, svg, text.replace(" ", ""), False)
        boxes = cm.glyph_boxes(svg)
        if mode == "columns":
            boxes = [(y0, -x1, y1, -x0, cy, -cx) for (x0, y0, x1, y1, cx, cy) in boxes]
        if mode == "bidi":
            # A right-to-left text with left-to-right runs (digits, Latin): each step is judged in
            # the direction a reader's eye goes — right between two left-to-right letters, left
            # otherwise (within Hebrew, and the jumps between runs, which go the line's way).
            letters = [c for c in text if not c.isspace()]
            ltr = [c.isdigit() or c.isascii() for c in letters]
            mirrored, straight = cm.reading_steps(boxes, True), cm.reading_steps(boxes, False)
            k = [straight[i] if ltr[i] and ltr[i + 1] else mirrored[i] for i in range(len(letters) - 1)]
        else:
            k = cm.reading_steps(boxes, mode == "rtl")
        score = (k.count("right") + k.count("return") + 0.5 * k.count("down")) / len(k)
        # Kinsoku (CJK line breaking): a line (or column) that starts with a closing bracket or
        # a stop, or ends with an opening bracket — a "return" step onto or off such a letter.
        letters = [c for c in text if not c.isspace()]
        kinsoku = sum(1 for i, step in enumerate(k) if step == "return"
                      and (letters[i + 1] in NO_START or letters[i] in NO_END))
        rows.append({"case": case, "reading": score, "kinsoku": kinsoku, "coverage": fig["coverage"], "outside": fig["outside"],
                     "overlap": fig["overlap"], "glyphs": fig["glyphs"], "torn": len(fig["torn"])})
    ok = [r for r in rows if "error" not in r]
    print(json.dumps({"text": name, "cases": len(rows), "failed": len(rows) - len(ok),
                      "reading_mean": round(st.mean(r["reading"] for r in ok), 3),
                      "coverage_mean": round(st.mean(r["coverage"] for r in ok), 3),
                      "outside_max": round(max(r["outside"] for r in ok), 4),
                      "overlap_max": round(max(r["overlap"] for r in ok), 4),
                      "torn": sum(r["torn"] for r in ok), "glyphs": sum(r["glyphs"] for r in ok),
                      "kinsoku": sum(r["kinsoku"] for r in ok),
                      "errors": [r for r in rows if "error" in r][:2]}, ensure_ascii=False))
