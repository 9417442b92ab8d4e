#!/usr/bin/env python3
"""How long a replay page takes to open, phase by phase, in headless Chromium (real time).

    scripts/measure-replay-load.py [--loads N] [--floor] PAGE.html [PAGE2.html ...]

Loads each page N times (default 5; pages alternate, so a changing machine load hits them
alike), each time with a fresh profile, and reads the page's data-phase-ms: when three.js had
run (script), the data was read, the WebGL context made, the scene built, its shaders compiled,
and the first frame drawn, ms from navigation. Prints every load, then the median of each phase's
own duration and of the total per page. --floor adds a page of our own making with nothing of
the viewer in it (Debian's three.min.js inlined, one lit sphere, the same phases): what the
browser and three.js cost by themselves. Python 3, standard library only; needs chromium."""

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

FLAGS = ["--headless", "--no-sandbox", "--no-first-run", "--disable-dev-shm-usage",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1200,800",
         "--timeout=15000", "--dump-dom"]


THREE_JS = "/usr/share/javascript/three/build/three.min.js"
FLOOR_PAGE = """<!DOCTYPE html><html><body><script>%s</script><script>
const phases = {script: performance.now()};
phases.data = performance.now();
const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);
phases.context = performance.now();
const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0x404850, 0.75));
scene.add(new THREE.DirectionalLight(0xffffff, 0.8));
scene.add(new THREE.Mesh(new THREE.SphereBufferGeometry(1, 24, 16),
                         new THREE.MeshStandardMaterial({color: 0x2ab0a0, roughness: 0.5})));
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.01, 100);
camera.position.set(0, -4, 2);
camera.lookAt(0, 0, 0);
phases.scene = performance.now();
renderer.compile(scene, camera);
phases.shaders = performance.now();
requestAnimationFrame(function () {
  renderer.render(scene, camera);
  renderer.getContext().finish();
  phases.frame = performance.now();
  document.body.dataset.phaseMs =
      Object.keys(phases).map(function (k) { return k + '=' + Math.round(phases[k]); }).join(',');
  document.body.dataset.replayStatus = 'ready';
});
</script></body></html>
"""


def load(browser, page):
    """The page's phases {name: ms from navigation}, in the page's order."""
    with tempfile.TemporaryDirectory() as profile:
        done = subprocess.run([browser, f"--user-data-dir={profile}", *FLAGS,
                               "file://" + os.path.abspath(page)],
                              capture_output=True, text=True, timeout=120)
    body = re.search(r"<body([^>]*)>", done.stdout)
    attrs = dict(re.findall(r'([\w-]+)="([^"]*)"', body.group(1))) if body else {}
    if attrs.get("data-replay-status") != "ready" or "data-phase-ms" not in attrs:
        sys.exit(f"{page}: the page did not get ready (data-replay-status "
                 f"{attrs.get('data-replay-status')!r}); open it in a browser to see why")
    return {k: int(v) for k, v in (kv.split("=") for kv in attrs["data-phase-ms"].split(","))}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--loads", type=int, default=5)
    parser.add_argument("--floor", action="store_true")
    parser.add_argument("pages", nargs="*")
    args = parser.parse_args()
    if not args.pages and not args.floor:
        parser.error("give a replay page (snakebot replay GENOME --out PAGE), or --floor")
    if args.loads < 1:
        parser.error("--loads must be 1 or more")
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not browser:
        sys.exit("chromium not found: apt-get install chromium (or ./scripts/install-deps.sh)")
    for page in args.pages:
        if not os.path.isfile(page):
            sys.exit(f"{page}: no such file (write one with snakebot replay GENOME --out PAGE)")
    work = tempfile.TemporaryDirectory()
    if args.floor:
        if not os.path.isfile(THREE_JS):
            sys.exit(f"{THREE_JS} not found: apt-get install libjs-three")
        floor = os.path.join(work.name, "floor.html")
        with open(THREE_JS) as f, open(floor, "w") as out:
            out.write(FLOOR_PAGE % f.read())
        args.pages.append(floor)
    runs = {page: [] for page in args.pages}
    for _ in range(args.loads):
        for page in args.pages:
            phases = load(browser, page)
            runs[page].append(phases)
            print(page, " ".join(f"{k}={v}" for k, v in phases.items()),
                  f"load={os.getloadavg()[0]:.1f}", flush=True)
    for page, loads in runs.items():
        names = list(loads[0])
        # Each phase's own duration: from the end of the one before (navigation for the first).
        own = {n: statistics.median(p[n] - (p[names[i - 1]] if i else 0) for p in loads)
               for i, n in enumerate(names)}
        total = statistics.median(p[names[-1]] for p in loads)
        print(f"{page}: median ms " + ", ".join(f"{n} {own[n]:.0f}" for n in names) +
              f"; first frame {total:.0f} (min {min(p[names[-1]] for p in loads)}, "
              f"max {max(p[names[-1]] for p in loads)}, {len(loads)} loads)")


if __name__ == "__main__":
    main()
