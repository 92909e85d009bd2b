#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Rebuilds Callipack's equivalents of the paper's figures (Xu & Kaplan, GI 2007: Figs. 1, 10-17)
# from the inputs in this folder, with callipack-cli alone. docs/gallery.md shows them.
#
#   examples/figures/rebuild.sh [--cli PATH] [--out DIR] [FIGURE ...]
#
#   --cli PATH   callipack-cli to use (default: build/bin/callipack-cli from the repository root)
#   --out DIR    write each figure to DIR/<figure>/ (default: into the figure's own folder, which
#                updates the committed gallery)
#   FIGURE       folder names (fig01-elephant ...); default: all of them
#
# Each figure writes figure.callipack (the project: open it in the editor to go on by hand),
# figure.svg, figure.png (the glyphs over the container)
# and report.json (pack --report). Each function below is the figure's whole recipe.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
cli="$here/../../build/bin/callipack-cli"
out=""
figures=""
while [ $# -gt 0 ]; do
    case "$1" in
        --cli) cli=$2; shift 2 ;;
        --out) out=$2; shift 2 ;;
        -h|--help) sed -n '4,17p' "$0"; exit 0 ;;
        -*) echo "rebuild.sh: unknown option $1" >&2; exit 2 ;;
        *) figures="$figures $1"; shift ;;
    esac
done
[ -x "$cli" ] || { echo "rebuild.sh: no callipack-cli at $cli (build first, or give --cli)" >&2; exit 2; }
all="fig01-elephant fig10-typefaces fig11-mona-lisa fig12-freedom-slavery fig13-successful fig14a-seal-bird
     fig14b-muse fig15-da-vinci-code fig16a-graceful fig16b-like-a-bird fig17a-gi-2007 fig17b-laugh-cry"
[ -n "$figures" ] || figures=$all

# pack FIGURE-FOLDER ARGS...: pack into the figure's outputs (the judge off: the same result on
# every machine, whatever Tesseract data it has).
pack() {
    "$cli" pack "$@" --judge none --project "$dst/figure.callipack" --out "$dst/figure.svg" --report "$dst/report.json"
}
# The picture, as render draws it by default: the container in grey under the glyphs and the
# container's detail (thin parts, exclusions) in ink.
picture() {
    "$cli" render "$dst/figure.callipack" --out "$dst/figure.svg"
    "$cli" render "$dst/figure.callipack" --out "$dst/figure.png"
}

# Fig. 1: "elephant" in an elephant (the bundled sample's drawing), every default.
fig01_elephant() {
    pack --container "$src/container.svg" --text elephant
}

# Fig. 10: the best fit of 'a' and 'A' in the paper's four typefaces, each in the same subregion
# (eight copies of it): the eight letters are seeded one per copy, then each is given one
# typeface and case by a patch (set), as the editor's candidate browser would. report.json lists
# every candidate's cost per letter ("alternatives"); docs/gallery.md tabulates them.
fig10_typefaces() {
    pack --container "$src/container.svg" --text "a a a a a a a a" --seeds "$src/seeds.json"
    "$cli" set "$dst/figure.callipack" --patch "$src/patch.json"
}

# Fig. 11: "Mona Lisa" in a portrait whose container is taken by brightness (§3.1, Fig. 3):
# hair, eyes, nose and mouth are ink; the nose and mouth are excluded from the packing and drawn
# from the container.
fig11_mona_lisa() {
    pack --image "$src/photo.png" --mask "$src/mask.png" --container-mode brightness \
         --constraints "$src/constraints.json" --text "Mona Lisa"
}

# Fig. 12: "freedom" and "slavery" in a bearded portrait by brightness (threshold 60: the face
# light, hair and beard dark, eyes and nose kept as detail); the O and M are drawn rough (§4)
# like facial hair.
fig12_freedom_slavery() {
    pack --image "$src/photo.png" --mask "$src/mask.png" --container-mode brightness --threshold 60 \
         --text "freedom slavery"
    "$cli" set "$dst/figure.callipack" --patch "$src/patch.json"
}

# Fig. 13: "successful" in a boat and its reflection, two parts of one container.
fig13_successful() {
    pack --container "$src/container.png" --text successful
}

# Fig. 14a: three copies of a seal-script 鳥 ('bird'), a shape letter imported from SVG (no
# Debian font has seal script), fill a bird.
fig14a_seal_bird() {
    pack --container "$src/container.png" --shape "$src/seal-bird.svg" --shape "$src/seal-bird.svg" \
         --shape "$src/seal-bird.svg"
}

# Fig. 14b: "Muse" and two notes (shape letters, the U+FFFC of text.txt) in a composer's profile.
fig14b_muse() {
    pack --container "$src/container.png" --text-file "$src/text.txt" --shape "$src/eighth-note.svg" \
         --shape "$src/beamed-notes.svg"
}

# Fig. 15: "Da Vinci Code" in a bearded head whose container is its darker half by brightness
# (blur 4: the sculpted texture smoothed into the shading).
fig15_da_vinci_code() {
    pack --image "$src/photo.png" --mask "$src/mask.png" --container-mode brightness --blur 4 \
         --text "Da Vinci Code" --case-policy as-typed
}

# Fig. 16a: a "graceful" dancer; arms and legs thinner than a letter are kept from the container.
fig16a_graceful() {
    pack --container "$src/container.png" --text graceful
}

# Fig. 16b: an airplane flying "like a bird"; its engines excluded (Fig. 6) and drawn as shapes,
# as the paper did with the propellers; the letters seeded along the fuselage (seeds.json), as
# the paper's user placed them (Fig. 4a).
fig16b_like_a_bird() {
    pack --container "$src/container.png" --constraints "$src/constraints.json" --seeds "$src/seeds.json" \
         --text "like a bird"
}

# Fig. 17a: "GI 2007" in a logo given as SVG (the container read from the drawing itself); its
# ring is a hole the letters go round.
fig17a_gi_2007() {
    pack --container "$src/container.svg" --text "GI 2007" --case-policy as-typed
}

# Fig. 17b: "laugh" and "cry", each word given its half of a face by a word region.
fig17b_laugh_cry() {
    pack --container "$src/container.png" --constraints "$src/constraints.json" --text "laugh cry"
}

status=0
for figure in $figures; do
    src="$here/$figure"
    [ -d "$src" ] || { echo "rebuild.sh: no figure $figure (one of: $(echo $all))" >&2; exit 2; }
    dst=${out:+$out/$figure}
    dst=${dst:-$src}
    mkdir -p "$dst"
    fn=$(echo "$figure" | tr '-' '_')
    echo "== $figure"
    if ! ( "$fn" && picture ) >"$dst/log.txt" 2>&1; then
        echo "rebuild.sh: $figure failed:" >&2
        cat "$dst/log.txt" >&2
        status=1
        continue
    fi
done
exit $status
