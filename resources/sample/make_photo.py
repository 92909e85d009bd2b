#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Makes elephant-photo.png, the project's own stand-in "photo" for the segmentation step: the
elephant drawing (elephant.svg) painted grey with noise over a drawn sky, grass and bushes.
A developer tool (needs python3-opencv, python3-numpy, librsvg2-bin); the build never runs it.

    rsvg-convert -w 480 resources/sample/elephant.svg -o /tmp/eleph480.png
    python3 resources/sample/make_photo.py /tmp/eleph480.png resources/sample/elephant-photo.png
"""
import sys

import cv2
import numpy as np

rng = np.random.default_rng(7)
W, H = 600, 420
y = np.linspace(0, 1, H)[:, None, None]
sky = np.array([235, 200, 150], float)   # BGR
grass = np.array([60, 150, 90], float)
horizon = 0.55
bg = np.where(y < horizon, sky * (1 - y * 0.3), grass * (0.8 + 0.4 * (y - horizon)))
bg = np.ascontiguousarray(np.broadcast_to(bg, (H, W, 3)), dtype=np.float64).copy()
bg += rng.normal(0, 9, (H, W, 3))
for _ in range(40):
    cx, cy, r = int(rng.integers(0, W)), int(rng.integers(int(H * 0.5), H)), int(rng.integers(8, 30))
    cv2.circle(bg, (cx, cy), r, (float(40 + rng.integers(0, 30)), float(110 + rng.integers(0, 40)), 60.0), -1)
bg = cv2.GaussianBlur(bg, (0, 0), 2.0)
e = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED)
gray = e if e.ndim == 2 else cv2.cvtColor(e[:, :, :3], cv2.COLOR_BGR2GRAY)
alpha = np.clip(((255.0 - gray) / 255.0 - 0.1) / 0.8, 0, 1)
h, w = alpha.shape
ox, oy = (W - w) // 2, (H - h) // 2 + 10
skin = np.full((h, w, 3), (118, 122, 128), float) + rng.normal(0, 7, (h, w, 3))
skin *= np.linspace(1.1, 0.8, h)[:, None, None]
roi = bg[oy:oy + h, ox:ox + w]
a = alpha[:, :, None]
roi[:] = roi * (1 - a) + skin * a
cv2.imwrite(sys.argv[2], np.clip(bg, 0, 255).astype(np.uint8), [cv2.IMWRITE_PNG_COMPRESSION, 9])
