"""The endpoints of `aclight view` (docs/view.md) against the commands they stand for: /frame
pixels == those of the PNG `aclight render` writes for the same parameters, /sky == `aclight sky --json`,
/curves == `aclight curves -o`; bad parameters are 400 with a message and the server lives on;
SIGTERM stops it cleanly. Usage: view_endpoints_test.py ACLIGHT TMPDIR"""
import json
import os
import subprocess
import sys
import urllib.parse

from png_pixels import png_pixels
from view_server import ViewServer

cli, tmp = sys.argv[1], sys.argv[2]
os.makedirs(tmp, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run([cli, *args], capture_output=True, check=True)


server = ViewServer(cli)
try:
    # /frame: the same pixels as render (encoded for speed, so not the same bytes).
    frames = [
        {"t": "0.5"},
        {"t": "0.25", "group": "3", "view": "perspective", "size": "320x200"},
        {"time": "12345.5", "view": "perspective", "size": "400x240", "model": "legacy-terrain",
         "compare": "retail-terrain", "fog": "off"},
        {"t": "0.8", "terrain": "flat", "albedo": "white", "size": "128x96", "eye": "300,300,80",
         "target": "400,400,0", "fov": "50", "lod": "full"},
        {"t": "0.6", "view": "perspective", "size": "256x144", "sky": "gradient", "lod": "full"},
    ]
    for i, q in enumerate(frames):
        status, body, ctype = server.get("/frame?" + urllib.parse.urlencode(q))
        out = os.path.join(tmp, "render_%d.png" % i)
        args = ["render", "builtin", "-o", out]
        for k, v in q.items():
            args += ["--" + k, v]
        run(*args)
        with open(out, "rb") as f:
            expected = f.read()
        check(status == 200 and ctype == "image/png" and png_pixels(body) == png_pixels(expected),
              "/frame %s == render %s" % (q, " ".join(args[3:])))
    # /sky: sky --json, for a day fraction with a group and for a server time.
    for q in [{"t": "0.5"}, {"t": "0.1", "group": "2"}, {"time": "7620.25"}]:
        status, body, ctype = server.get("/sky?" + urllib.parse.urlencode(q))
        args = ["sky", "builtin", "--json"]
        for k, v in q.items():
            args += ["--" + k, v]
        expected = run(*args).stdout
        check(status == 200 and ctype == "application/json" and body == expected,
              "/sky %s == sky --json" % q)
    # /curves: the curves plot.
    out = os.path.join(tmp, "curves.png")
    run("curves", "builtin", "--group", "4", "-o", out)
    status, body, _ = server.get("/curves?group=4")
    with open(out, "rb") as f:
        check(status == 200 and body == f.read(), "/curves?group=4 == curves --group 4")
    # The page.
    status, body, ctype = server.get("/")
    check(status == 200 and ctype.startswith("text/html") and b'id="time"' in body, "/ is the page")
    # Bad parameters: 400 with a message naming what is wrong.
    bad = [
        ("/frame?t=0.5&model=phong", b"unknown model"),
        ("/frame?t=noon", b"not a finite number"),
        ("/frame?t=0.5&size=100000x100000", b"--size"),
        ("/frame?t=0.5&size=4000x4000", b"size: at most"),
        ("/frame?t=0.5&size=0x0", b"--size"),
        ("/frame?t=0.5&group=99", b"day group 99"),
        ("/frame?t=0.5&group=-1", b"--group"),
        ("/frame", b"exactly one of t"),
        ("/frame?t=0.5&time=3", b"exactly one of t"),
        ("/frame?t=0.5&t=0.6", b"given twice"),
        ("/frame?t=0.5&colour=red", b"unknown parameter"),
        ("/frame?t=0.5&terrain=/etc/passwd", b"terrain: builtin, flat or cell"),
        ("/frame?t=0.5&terrain=cell", b"without --cell"),
        ("/frame?t=0.5&view=side", b"--view"),
        ("/frame?t=0.5&eye=1,2,3&lod=full", b"--eye and --target"),
        ("/frame?t=0.5&fov=wide", b"fov"),
        ("/frame?t=0.5&objects=on", b"without --portal"),
        ("/frame?t=0.5&objects=yes", b"objects: on or off"),
        ("/frame?t=0.5&sky=retail", b"--portal"),
        ("/sky?t=abc", b"not a finite number"),
        ("/sky?t=0.5&group=20", b"day group 20"),
        ("/curves?group=x", b"--group"),
        ("/curves?width=10", b"width"),
    ]
    for path, message in bad:
        status, body, _ = server.get(path)
        check(status == 400 and message in body, "%s -> 400 (%s)" % (path, body.decode().strip()))
    status, _, _ = server.get("/nothing")
    check(status == 404, "/nothing -> 404")
    status, body, _ = server.get("/frame?t=0.5")
    check(status == 200, "the server still serves frames after the bad requests")
    # /region: the builtin landscape is 4 x 4 landblocks of 192 units, so its box (the orbit
    # camera's) is 768 units wide and deep; flat terrain is level ground at z = 0.
    status, body, _ = server.get("/region")
    scenes = json.loads(body)["scenes"]
    b, f = scenes["builtin"], scenes["flat"]
    check(b["max"][0] - b["min"][0] == 768 and b["max"][1] - b["min"][1] == 768 and
          b["max"][2] > b["min"][2], "/region scenes.builtin is the 4 x 4 landscape's box (%s)" % b)
    check(f["min"][2] == 0 and f["max"][2] == 0, "/region scenes.flat is level at z = 0 (%s)" % f)
finally:
    code, rest = server.stop()
check(code == 0 and "stopped" in rest, "SIGTERM stops the server (exit %s)" % code)

# With --portal: /frame draws what `render --portal` draws (the sky pass, retail terrain
# textures, and the static objects when asked for).
assets = os.path.join(tmp, "assets")
run("synth", "assets", "-o", assets)
portal = os.path.join(assets, "client_portal.dat")
server = ViewServer(cli, extra=("--portal", portal))
try:
    for q in [{"t": "0.5", "view": "perspective", "size": "320x180", "objects": "on"},
              {"t": "0.3", "view": "perspective", "size": "256x144", "sky": "none",
               "albedo": "palette", "objects": "off"}]:
        status, body, _ = server.get("/frame?" + urllib.parse.urlencode(q))
        out = os.path.join(tmp, "render_portal.png")
        args = ["render", "builtin", "-o", out, "--portal", portal]
        for k, v in q.items():
            if k == "objects":
                args += ["--objects"] if v == "on" else []
            else:
                args += ["--" + k, v]
        run(*args)
        with open(out, "rb") as fh:
            expected = fh.read()
        check(status == 200 and png_pixels(body) == png_pixels(expected),
              "/frame %s with --portal == render %s" % (q, " ".join(args[3:])))
    status, body, _ = server.get("/region")
    check(json.loads(body)["portal"] == portal, "/region names the portal")
finally:
    code, rest = server.stop()
check(code == 0, "the --portal server stops on SIGTERM (exit %s)" % code)
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
