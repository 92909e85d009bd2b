#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The hostile sweep of issue 19: every case of the issue, generated here, through the command
line, the editor (offscreen, --screenshot) and the shape import, each process under a 4 GB
address-space limit and a 60 s timeout. Prints one line per case and a summary; exit status 1
when any case crashed (a signal or status >= 128), hung, failed without a message, took more
than 10 s or 512 MB while being refused, or was accepted where it must be refused.

    tests/hostile/sweep.py --build build [--work /tmp/sweep] [--only NAME]

Not part of ctest (about two minutes on 2 cores); each case it found broken has its own test
(docs/reliability.md, "Hostile input")."""
import argparse
import base64
import gzip
import json
import os
import resource
import shutil
import stat
import struct
import subprocess
import sys
import time
import zlib

LIMIT_AS = 4 << 30
TIMEOUT = 60.0
REFUSE_SECONDS = 10.0
REFUSE_RSS_KB = 512 * 1024


# ---------------------------------------------------------------- inputs

def png(width, height, rows=None, declared=None):
    """A greyscale 8-bit PNG; `rows(y)` gives a row's bytes (default: white). `declared`
    (w, h) writes another size in the header than the data has."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    w, h = declared or (width, height)
    raw = b"".join(b"\0" + (rows(y) if rows else b"\xff" * width) for y in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def specks(size=800, step=4):
    return png(size, size, lambda y: bytes(0 if (y % step == 0 and x % step == 0) else 255 for x in range(size)))


def checkerboard(size):
    return png(size, size, lambda y: bytes(((x + y) & 1) * 255 for x in range(size)))


def disc(size=200):
    r2 = (size * 0.4) ** 2
    c = size / 2
    return png(size, size, lambda y: bytes(0 if (x - c) ** 2 + (y - c) ** 2 < r2 else 255 for x in range(size)))


def gif_bomb():
    # A 16000 x 4000 GIF of one colour: 35 bytes that declare 64 megapixels.
    return (b"GIF89a" + struct.pack("<HH", 16000, 4000) + b"\x80\x00\x00" + b"\x00\x00\x00\xff\xff\xff"
            + b"," + struct.pack("<HHHH", 0, 0, 16000, 4000) + b"\x00" + b"\x02\x02\x44\x01\x00" + b";")


def svg_with_local_image(target):
    return ('<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="200" height="200">'
            f'<image x="0" y="0" width="200" height="200" xlink:href="file://{target}"/></svg>').encode()


def svg_circle():
    return b'<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><circle cx="50" cy="50" r="40"/></svg>'


def svgz_bomb(compressed_bytes=1_900_000):
    # gzip of a well-formed SVG whose body repeats one element: ~1000:1.
    body = b'<rect x="1" y="1" width="1" height="1"/>' * 25000
    out = gzip.compress(b'<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">', 9)
    parts = [out]
    chunk = gzip.compress(body, 9)
    while sum(map(len, parts)) < compressed_bytes:
        parts.append(chunk)  # concatenated gzip members inflate one after the other
    parts.append(gzip.compress(b"</svg>", 9))
    return b"".join(parts)


def svg_million_elements():
    return (b'<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="1000"><path d="M0 0'
            + b" L1 1" * 1_000_000 + b' Z"/></svg>')


def sample_project(root):
    with open(os.path.join(root, "resources/sample/sample.callipack")) as f:
        return json.load(f)


def with_(project, **changes):
    p = json.loads(json.dumps(project))
    p.update(changes)
    return json.dumps(p).encode()


def projects(root, work):
    base = sample_project(root)
    out = {}
    svg = base64.b64encode(svg_with_local_image(os.path.join(work, "secret.png"))).decode()
    out["project-photo-svg-href"] = with_(base, photo=svg)
    c = dict(base["container"]); c["image"] = svg
    out["project-container-svg-href"] = with_(base, container=c)
    square = [10.5, 10.5, 20.5, 10.5, 20.5, 20.5, 10.5, 20.5]
    out["project-200k-curves"] = with_(base, constraints=[{"kind": "exclusion", "points": square}] * 200_000)
    out["project-forced-curves-2.8MB"] = with_(base, constraints=[{"kind": "forced-cluster", "points": square * 8}] * 20_000)
    out["project-1M-stroke-points"] = with_(base, strokes=[{"kind": "foreground", "width": 4,
                                                           "points": [1.5, 2.5] * 1_000_000}])
    glyphs = json.loads(json.dumps(base["glyphs"]))
    glyphs[0]["candidates"] = glyphs[0]["candidates"] * 20_000
    out["project-160k-candidates"] = with_(base, glyphs=glyphs)
    candidates = dict(base["candidates"])
    candidates["typefaces"] = ["x\udc00y"] + candidates["typefaces"]
    out["project-lone-surrogate"] = json.dumps(dict(base, candidates=candidates), ensure_ascii=True).encode()
    letters = json.loads(json.dumps(base["letters"]))
    letters[1]["character"] = "\u0007"
    out["project-control-character"] = with_(base, letters=letters)
    for style in ("style-rough", "style-streamlines"):
        g = json.loads(json.dumps(base["glyphs"]))
        g[0]["outline"]["elements"] = [["M", 0, 0], ["L", 990_000, 0], ["L", 990_000, 990_000],
                                       ["L", 0, 990_000], ["L", 0, 0]]
        ls = json.loads(json.dumps(base["letters"]))
        for letter in ls:
            letter["style"] = {"guideCurves": [], "id": style, "parameters": {}}
        out[f"project-{style}-1e6-outline"] = with_(base, glyphs=g, letters=ls)
    out["project-truncated"] = with_(base)[:-5000]
    return out


# ---------------------------------------------------------------- running

def run(cmd, env, cwd):
    """(status, seconds, max RSS in kB, stderr) of one process under the limits."""
    def limits():
        resource.setrlimit(resource.RLIMIT_AS, (LIMIT_AS, LIMIT_AS))
        os.setsid()
    started = time.monotonic()
    with open(os.path.join(cwd, "stderr.txt"), "wb") as err:
        p = subprocess.Popen(cmd, env=env, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                             stderr=err, preexec_fn=limits)
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() - started > TIMEOUT:
                os.killpg(p.pid, 9)
                pid, status, usage = os.wait4(p.pid, 0)
                return "hang", time.monotonic() - started, usage.ru_maxrss, ""
            time.sleep(0.01)
    seconds = time.monotonic() - started
    with open(os.path.join(cwd, "stderr.txt"), "rb") as f:
        text = f.read().decode("utf-8", "replace").strip()
    code = -os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)
    return code, seconds, usage.ru_maxrss, text


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--work", default="/tmp/callipack-sweep")
    ap.add_argument("--only", default="")
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    build = os.path.abspath(args.build)
    cli, editor = os.path.join(build, "bin/callipack-cli"), os.path.join(build, "bin/callipack")
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    runtime = os.path.join(work, "runtime")
    os.makedirs(runtime, mode=0o700, exist_ok=True)
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", XDG_CONFIG_HOME=os.path.join(work, "config"),
               XDG_DATA_HOME=os.path.join(work, "data"), XDG_RUNTIME_DIR=runtime, LC_ALL="C.UTF-8")
    env.pop("CALLIPACK_PLUGIN_PATH", None)

    def put(name, data):
        path = os.path.join(work, name)
        with open(path, "wb") as f:
            f.write(data)
        return path

    put("secret.png", disc(64))
    sample_container = put("disc.png", disc(200))
    images = {
        "two-diagonal-pixels.png": png(2, 2, lambda y: bytes(0 if x == y else 255 for x in range(2))),
        "40000-specks.png": specks(),
        "header-100000x100000.png": png(8, 8, declared=(100000, 100000)),
        "gif-16000x4000.gif": gif_bomb(),
        "svg-local-image.svg": svg_with_local_image(os.path.join(work, "secret.png")),
        "svgz-bomb.svg": svgz_bomb(),
        "truncated.png": disc(200)[:300],
        "zero-bytes.png": b"",
        "text-as-image.png": b"not an image at all\n" * 10,
    }
    fifo = os.path.join(work, "fifo")
    if not os.path.exists(fifo):
        os.mkfifo(fifo)
    ten_thousand = put("10000-letters.txt", ("abcdefghij " * 1000).encode())

    cases = []  # (name, interface, argv, must_refuse, legitimately_large)
    for name, data in images.items():
        path = put(name, data)
        cases.append((name, "cli", [cli, "pack", "--container", path, "--text", "hello", "--out", "o.svg"], True, False))
    cases += [
        ("checkerboard-2048.png", "cli", [cli, "pack", "--container", put("checker-2048.png", checkerboard(2048)),
                                          "--text", "hello", "--judge", "none", "--out", "o.svg"], False, True),
        ("seeds-/dev/zero", "cli", [cli, "pack", "--container", sample_container, "--text", "hi", "--seeds", "/dev/zero", "--out", "o.svg"], True, False),
        ("constraints-/dev/urandom", "cli", [cli, "pack", "--container", sample_container, "--text", "hi", "--constraints", "/dev/urandom", "--out", "o.svg"], True, False),
        ("seeds-fifo", "cli", [cli, "pack", "--container", sample_container, "--text", "hi", "--seeds", fifo, "--out", "o.svg"], True, False),
        ("text-invalid-utf8", "cli", [cli.encode(), b"pack", b"--container", sample_container.encode(), b"--text", b"h\xffi", b"--out", b"o.svg"], True, False),
        ("text-control-character", "cli", [cli, "pack", "--container", sample_container, "--text", "h\x07i", "--out", "o.svg"], True, False),
        ("text-only-spaces", "cli", [cli, "pack", "--container", sample_container, "--text", "   ", "--out", "o.svg"], True, False),
        ("text-10000-letters", "cli", [cli, "pack", "--container", sample_container, "--text-file", ten_thousand, "--out", "o.svg"], True, False),
        ("out-equals-project", "cli", [cli, "pack", "--container", sample_container, "--text", "hi", "--project", "p.svg", "--out", "p.svg"], True, False),
        # A lone surrogate cannot be UTF-8: in an argument it comes as its WTF-8 bytes.
        ("font-lone-surrogate", "cli", [cli.encode(), b"pack", b"--container", sample_container.encode(), b"--text", b"hi",
                                        b"--fonts", b"x\xed\xb0\x80y", b"--out", b"o.svg"], True, False),
    ]
    shapes = {
        "shape-local-image.svg": svg_with_local_image(os.path.join(work, "secret.png")),
        "shape-svgz-bomb.svg": svgz_bomb(),
        "shape-1M-elements.svg": svg_million_elements(),
        "shape-malformed.svg": b"<svg><path d='M0 0 L",
        "shape-circle.svg": svg_circle(),
    }
    for name, data in shapes.items():
        path = put(name, data)
        cases.append((name, "shape", [cli, "pack", "--container", sample_container, "--shape", path, "--out", "o.svg"],
                      name != "shape-circle.svg", False))
    for name, data in projects(root, work).items():
        path = put(name + ".callipack", data)
        cases.append((name, "editor", [editor, path, "--screenshot", "shot.png"],
                      name in ("project-photo-svg-href", "project-container-svg-href", "project-200k-curves",
                               "project-forced-curves-2.8MB", "project-1M-stroke-points", "project-160k-candidates",
                               "project-lone-surrogate", "project-control-character", "project-truncated"), False))
        # (A project with a style over a huge glyph opens: the style refuses that glyph, which is
        # drawn as plain ink with a badge; its render refuses to export, naming the letter.)
        cases.append((name, "cli-render", [cli, "render", "--out", "o.svg", path],
                      not name.startswith("project-style"), False))
        if name.startswith("project-style"):
            cases.append((name, "cli-ps", [cli, "render", "--out", "o.ps", path], True, False))
    # Plugins: a library whose constructor crashes, on the plugin path of every command.
    crash_dir = os.path.join(build, "tests/fixture-plugins/d")
    if os.path.isdir(crash_dir):
        for name, argv in (("plugins", [cli, "plugins"]),
                           ("pack", [cli, "pack", "--container", sample_container, "--text", "hi", "--out", "o.svg"]),
                           ("editor", [editor, "--screenshot", "shot.png"])):
            # Each with a data folder of its own: the first process to meet the plugin.
            penv = dict(env, CALLIPACK_PLUGIN_PATH=crash_dir, XDG_DATA_HOME=os.path.join(work, "data-" + name))
            shutil.rmtree(penv["XDG_DATA_HOME"], ignore_errors=True)
            cases.append(("crash-on-load-plugin " + name, "plugin", argv, False, False, penv))

    bad = 0
    print(f"{'case':40} {'through':10} {'status':>6} {'s':>6} {'MB':>6}  first line of stderr")
    for case in cases:
        name, through, argv, must_refuse, large = case[:5]
        case_env = case[5] if len(case) > 5 else env
        if args.only and args.only not in name:
            continue
        cwd = os.path.join(work, "run")
        os.makedirs(cwd, exist_ok=True)
        for leftover in os.listdir(cwd):
            os.remove(os.path.join(cwd, leftover))
        status, seconds, rss, text = run(argv, case_env, cwd)
        problems = []
        if status == "hang":
            problems.append("hang")
        elif status < 0 or status >= 128:
            problems.append("crash")
        elif status != 0 and not text:
            problems.append("no message")
        elif status == 0 and must_refuse:
            problems.append("accepted")
        if status != 0 and not large and (seconds > REFUSE_SECONDS or rss > REFUSE_RSS_KB):
            problems.append("over budget")
        if status != 0 and status != "hang":
            # (The editor's --screenshot is a picture of the window, not an output of the file.)
            written = [f for f in os.listdir(cwd) if f not in ("stderr.txt", "shot.png")]
            if written:
                problems.append("left " + ",".join(written))
        bad += bool(problems)
        lines = [l for l in text.splitlines() if l.startswith("callipack")] or text.splitlines()
        first = lines[0][:90] if lines else ""
        print(f"{name:40} {through:10} {status!s:>6} {seconds:6.2f} {rss / 1024:6.0f}  {first}"
              + (f"   <-- {', '.join(problems)}" if problems else ""))
        sys.stdout.flush()
    print(f"\n{len(cases)} cases, {bad} with a problem")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
