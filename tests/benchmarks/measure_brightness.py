#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Containers by brightness against silhouettes (issue 15, item 1; docs/segmentation.md § Brightness),
# a development tool, not run by ctest (it needs python3-opencv and ../shared/data):
#
#   /usr/bin/python3 tests/benchmarks/measure_brightness.py [T …]
#
# For each of the 8 shared photos with their dense scribbles: `segment --method grabcut` as a
# silhouette (threshold 128) and by brightness at each T. Per T: the IoU of the two containers'
# outlines (each component's outer contour filled) and the share of the outline's area the
# brightness container leaves as holes (the interior detail it keeps).
import sys, os, subprocess, cv2, numpy as np, statistics as st
here=os.path.dirname(os.path.abspath(__file__))
D=os.path.join(here,'../../../shared/data/segmentation'); cli=os.path.join(here,'../../build/bin/callipack-cli')
out=os.environ.get('OUT','/tmp/callipack-brightness'); os.makedirs(out, exist_ok=True)
FG=np.array([0xCF,0xFF,0xFF]); BG=np.array([0x00,0x00,0xDB])
ts=[int(t) for t in sys.argv[1:]] or [16,32,48,64,96,128]
def iou(a,b):
    return (a&b).sum()/max(1,(a|b).sum())
res={t:[] for t in ts}; sil={}; det={}
def filled(m):
    c,_=cv2.findContours(m.astype(np.uint8),cv2.RETR_EXTERNAL,cv2.CHAIN_APPROX_NONE)
    o=np.zeros(m.shape,np.uint8); cv2.drawContours(o,c,-1,1,-1); return o>0
for f in sorted(os.listdir(D+'/images')):
    n=f[:-4]; s=cv2.imread(f'{D}/scribbles-dense/{n}.png')
    fg=f'{out}/{n}-fg.png'; bg=f'{out}/{n}-bg.png'
    cv2.imwrite(fg,np.all(s==FG,axis=2).astype(np.uint8)*255); cv2.imwrite(bg,np.all(s==BG,axis=2).astype(np.uint8)*255)
    base=[cli,'segment','--image',f'{D}/images/{f}','--fg-strokes',fg,'--bg-strokes',bg,'--method','grabcut']
    subprocess.run(base+['--container-mode','silhouette','--out',f'{out}/{n}-sil.png'],check=True,capture_output=True)
    a=cv2.imread(f'{out}/{n}-sil.png',0)<128
    for t in ts:
        r=subprocess.run(base+['--container-mode','brightness','--threshold',str(t),'--out',f'{out}/{n}-b{t}.png'],capture_output=True,text=True)
        if r.returncode: res[t].append(0.0); continue
        b=cv2.imread(f'{out}/{n}-b{t}.png',0)<128
        # holes: object pixels not ink, as a share of the silhouette
        fa=filled(a); fb=filled(b)
        res[t].append(iou(fa,fb)); det.setdefault(t,[]).append(1-b[fb].mean())
    print(n, ' '.join(f'{t}:{res[t][-1]:.3f}/{det[t][-1]:.3f}' for t in ts), flush=True)
print('detail', ' '.join(f'{t}:{st.mean(det[t]):.3f}' for t in ts)); print('mean', ' '.join(f'{t}:{st.mean(res[t]):.3f}' for t in ts), 'min', ' '.join(f'{t}:{min(res[t]):.3f}' for t in ts))
