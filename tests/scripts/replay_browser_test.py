#!/usr/bin/env python3
"""The replay page in a real browser: Debian's headless Chromium, WebGL through SwiftShader.

    tests/scripts/replay_browser_test.py SNAKEBOT SOURCE_DIR WORK_DIR

Writes replay pages with `snakebot replay` and loads them in headless Chromium:
  - the page says it is ready (body data-replay-status="ready") and logged nothing to the console
    (Chromium's log does not tell errors from other messages: any message fails), and reports its
    load phases in order (data-phase-ms);
  - a sensing genome's page shows rays (its HUD counts them);
  - screenshots at #t=2 and #t=12 (camera fixed, panels hidden) are not blank, and differ where
    the snake was and where it went (the page reports the snake's box on the screen), while the
    rest of the view stays the same;
  - scripts/measure-replay-load.py measures the page and its floor page (one load each);
  - the checks catch a broken page: the same page with its viewer broken on purpose must fail them.
Fails (exit 1) with one line per problem. Python 3, standard library only."""

import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

# The browser's window, and the page's view inside it (#size=): in --dump-dom mode the window
# keeps room for browser controls that --screenshot mode does not, so the view is fixed smaller.
WINDOW = (1000, 800)
WIDTH, HEIGHT = 960, 640
PHASES = ["script", "data", "context", "scene", "shaders", "frame"]
CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--no-first-run", "--disable-dev-shm-usage",
    # WebGL without a GPU: ANGLE on SwiftShader, Chromium's software renderer.
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--hide-scrollbars", f"--window-size={WINDOW[0]},{WINDOW[1]}",
    # Virtual time: the page's animation frames run until the budget is spent, however slow the
    # machine.
    "--virtual-time-budget=4000",
    "--enable-logging=stderr", "--v=0",
]


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("replay_browser_test: chromium not found; install it (apt-get install chromium, "
             "or ./scripts/install-deps.sh)")


def run_chromium(profile, url, *extra):
    """(stdout, console messages) of one headless run."""
    done = subprocess.run([chromium(), f"--user-data-dir={profile}", *CHROMIUM_FLAGS, *extra, url],
                          capture_output=True, text=True, timeout=240)
    console = [line for line in done.stderr.splitlines() if ":CONSOLE" in line]
    return done.stdout, console


def load(profile, page, fragment):
    """The body's attributes and the console messages of `page` opened at #fragment."""
    dom, console = run_chromium(profile, f"file://{page}#{fragment}", "--dump-dom")
    match = re.search(r"<body([^>]*)>", dom)
    attrs = dict(re.findall(r'([\w-]+)="([^"]*)"', match.group(1))) if match else {}
    return attrs, console, dom


def screenshot(profile, page, fragment, png):
    _, console = run_chromium(profile, f"file://{page}#{fragment}", f"--screenshot={png}")
    return read_png(png), console


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    at, idat, header = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError(f"{path}: PNG kind {depth}/{colour}/{interlace} not handled")
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            corner = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def box_of(attrs):
    """The page's snake box in screenshot pixels, grown by 6 pixels."""
    l, t, r, b = (float(v) for v in attrs["data-snake-box"].split(","))
    return l - 6, t - 6, r + 6, b + 6


def inside(box, x, y):
    return box[0] <= x <= box[2] and box[1] <= y <= box[3]


def check_page(profile, work, page, problems, label):
    """Every check of one sensorless corridor page; appends what fails to `problems`."""
    before = len(problems)
    fixed = f"follow=0&hud=0&size={WIDTH}x{HEIGHT}"
    attrs2, console2, _ = load(profile, page, "t=2&" + fixed)
    attrs12, console12, _ = load(profile, page, "t=12&" + fixed)
    for t, attrs, console in ((2, attrs2, console2), (12, attrs12, console12)):
        if attrs.get("data-replay-status") != "ready":
            problems.append(f"{label} at t={t}: data-replay-status is "
                            f"{attrs.get('data-replay-status')!r}, not 'ready'")
        if console:
            problems.append(f"{label} at t={t}: console messages: " + " | ".join(console[:3]))
        # The load phases the page reports (docs/manual.md "Load time"), each after the last.
        phases = [kv.split("=") for kv in attrs.get("data-phase-ms", "").split(",") if "=" in kv]
        names = [k for k, _ in phases]
        if names != PHASES or any(int(a[1]) > int(b[1]) for a, b in zip(phases, phases[1:])):
            problems.append(f"{label} at t={t}: data-phase-ms is "
                            f"{attrs.get('data-phase-ms')!r}, not the phases {PHASES} in order")
    if len(problems) > before:
        return
    (_, _, rows2), c2 = screenshot(profile, page, "t=2&" + fixed, os.path.join(work, "t2.png"))
    (_, _, rows12), c12 = screenshot(profile, page, "t=12&" + fixed, os.path.join(work, "t12.png"))
    # The view is the screenshot's top-left WIDTH x HEIGHT pixels.
    w, h = WIDTH, HEIGHT
    if c2 or c12:
        problems.append(f"{label}: console messages while taking screenshots: {(c2 + c12)[:3]}")
    # Not blank: the 3D view draws many colours (floor, grid, boxes, shaded spheres).
    colours = {rows2[y][x] for y in range(0, h, 4) for x in range(0, w, 4)}
    if len(colours) < 50:
        problems.append(f"{label}: the t=2 screenshot is blank ({len(colours)} colours)")
        return
    box2, box12 = box_of(attrs2), box_of(attrs12)
    changed_in = {2: 0, 12: 0}
    area = {2: 0, 12: 0}
    changed_elsewhere = 0
    for y in range(h):
        for x in range(w):
            a, b = rows2[y][x], rows12[y][x]
            changed = max(abs(a[0] - b[0]), abs(a[1] - b[1]), abs(a[2] - b[2])) > 24
            in2, in12 = inside(box2, x, y), inside(box12, x, y)
            area[2] += in2
            area[12] += in12
            changed_in[2] += changed and in2
            changed_in[12] += changed and in12
            changed_elsewhere += changed and not in2 and not in12
    for t in (2, 12):
        share = changed_in[t] / max(area[t], 1)
        if share < 0.05:
            problems.append(f"{label}: where the snake was at t={t} the screenshots differ in only "
                            f"{100 * share:.1f}% of {area[t]} pixels (boxes {box2} and {box12})")
    # Elsewhere only the centre of mass's trace grows between the two moments: a thin line.
    if changed_elsewhere > 0.01 * w * h:
        problems.append(f"{label}: {changed_elsewhere} pixels away from the snake differ: the "
                        "view moved, not the snake")
    print(f"{label}: {len(colours)} colours; changed {changed_in[2]} of {area[2]} pixels in the "
          f"t=2 snake box, {changed_in[12]} of {area[12]} in the t=12 box, {changed_elsewhere} "
          "elsewhere")


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    snakebot, source, build = (os.path.abspath(a) for a in sys.argv[1:])
    problems = []
    os.makedirs(build, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=build, prefix="replay_browser_") as work:
        profile = os.path.join(work, "profile")
        genomes = os.path.join(source, "configs", "genomes")
        page = os.path.join(work, "stage1.html")
        subprocess.run([snakebot, "replay", os.path.join(genomes, "evolved-stage1.xml"),
                        "--scene", "corridor", "--rough", "--out", page], check=True)
        check_page(profile, work, page, problems, "evolved-stage1 page")

        # A sensing genome: rays are cast and counted on the HUD.
        sensing = os.path.join(work, "sensing.html")
        subprocess.run([snakebot, "replay", os.path.join(genomes, "stage2-sensing.xml"),
                        "--scene", "corridor", "--rough", "--out", sensing], check=True)
        attrs, console, dom = load(profile, sensing, "t=6")
        cast = re.search(r'id="hud-sensors">(\d+) of 15 rays cast, (\d+) see something<', dom)
        if attrs.get("data-replay-status") != "ready" or console:
            problems.append(f"sensing page: status {attrs.get('data-replay-status')!r}, console "
                            f"{console[:3]}")
        elif not cast or int(cast.group(1)) == 0:
            problems.append("sensing page at t=6: the HUD shows no ray cast: "
                            + (cast.group(0) if cast else "no sensor line"))

        # scripts/measure-replay-load.py reads the page's phases and the floor page's, in real time.
        measured = subprocess.run([sys.executable,
                                   os.path.join(source, "scripts", "measure-replay-load.py"),
                                   "--loads", "1", "--floor", page],
                                  capture_output=True, text=True, timeout=300)
        summaries = [line for line in measured.stdout.splitlines() if ": median ms script " in line]
        if measured.returncode != 0 or len(summaries) != 2 or "shaders" not in summaries[0]:
            problems.append("measure-replay-load.py: exit " + str(measured.returncode) + ": " +
                            (measured.stdout + measured.stderr).strip()[-300:])

        # The checks must catch a broken viewer: here, one that cannot create its renderer.
        with open(page, encoding="utf-8") as f:
            text = f.read()
        broken_text = text.replace("new THREE.WebGLRenderer(", "new THREE.WebGLRendererBroken(", 1)
        if broken_text == text:
            problems.append("cannot break the page on purpose: its renderer call was not found")
        broken = os.path.join(work, "broken.html")
        with open(broken, "w", encoding="utf-8") as f:
            f.write(broken_text)
        caught = []
        check_page(profile, work, broken, caught, "broken page")
        if not caught:
            problems.append("the checks passed a page broken on purpose: they cannot fail")
        else:
            print(f"broken page, caught as it must be: {caught[0]}")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
