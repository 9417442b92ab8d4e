#!/usr/bin/env python3
"""Videos and filmstrips of a replay, end to end: `snakebot replay --video/--filmstrip` drives
Debian's headless Chromium and ffmpeg.

    tests/scripts/replay_video_test.py SNAKEBOT SOURCE_DIR WORK_DIR

Renders the shipped sidewinder genome in a 4-second trial, small and at a low frame rate:
  - a GIF (magic GIF89a) and an MP4 (an `ftyp` box, H.264) of the expected size and frame count
    (ffprobe -count_frames), whose frames differ below the time label (ffmpeg's framemd5) and are
    not blank;
  - a filmstrip PNG of N tiles side by side with the label band under them;
  - a progress line on stderr, and no temporary frames left behind (TMPDIR is a folder of the
    test's own), also when the encoder fails (a fake ffmpeg first on PATH): then exit 1 with
    ffmpeg's message, and no video written.
Fails (exit 1) with one line per problem. Python 3, standard library only."""

import os
import shutil
import stat
import struct
import subprocess
import sys
import tempfile

W, H, FPS, SECONDS = 160, 90, 3, 4.0
FRAMES = int(SECONDS * FPS) + 1  # 0 .. 4 s, the end included


def run(cmd, env):
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)


def probe(path):
    """(codec, width, height, frames read) of the first video stream."""
    done = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                           "-show_entries", "stream=codec_name,width,height,nb_read_frames",
                           "-of", "csv=p=0", path], capture_output=True, text=True, check=True)
    codec, width, height, frames = done.stdout.strip().split(",")
    return codec, int(width), int(height), int(frames)


def distinct_below_label(path):
    """How many distinct frames the video has once its top 30% (the time label) is cut away."""
    done = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-vf", "crop=iw:ih*0.7:0:ih*0.3",
                           "-f", "framemd5", "-"], capture_output=True, text=True, check=True)
    hashes = [line.split(",")[-1].strip() for line in done.stdout.splitlines()
              if line and not line.startswith("#")]
    return len(hashes), len(set(hashes))


def first_frame_colours(path):
    done = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-frames:v", "1", "-f", "rawvideo",
                           "-pix_fmt", "rgb24", "-"], capture_output=True, check=True)
    raw = done.stdout
    return len({raw[i:i + 3] for i in range(0, len(raw), 3)})


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    snakebot, source, build = (os.path.abspath(a) for a in sys.argv[1:])
    for tool in ("chromium", "ffmpeg", "ffprobe"):
        if not shutil.which(tool) and not (tool == "chromium" and shutil.which("chromium-browser")):
            sys.exit(f"replay_video_test: {tool} not found; install it (apt-get install "
                     f"{'chromium' if tool == 'chromium' else 'ffmpeg'}, or ./scripts/install-deps.sh)")
    problems = []
    os.makedirs(build, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=build, prefix="replay_video_") as work:
        tmp = os.path.join(work, "tmp")
        os.makedirs(tmp)
        env = dict(os.environ, TMPDIR=tmp)
        config = os.path.join(work, "short.toml")
        with open(config, "w") as f:
            f.write(f"[physics]\ntrial_duration_s = {SECONDS}\n")
        genome = os.path.join(source, "configs", "genomes", "sidewinder.xml")
        base = [snakebot, "replay", genome, "--config", config, "--video-size", f"{W}x{H}"]
        gif, mp4, strip = (os.path.join(work, n) for n in ("gait.gif", "gait.mp4", "strip.png"))

        done = run(base + ["--video", gif, "--fps", str(FPS), "--filmstrip", strip,
                           "--frames", "4"], env)
        if done.returncode != 0:
            problems.append(f"gif + filmstrip: exit {done.returncode}: {done.stderr.strip()[-400:]}")
        elif f"replay: video: {FRAMES} of {FRAMES} frames (100%)" not in done.stderr:
            problems.append(f"gif: no progress line on stderr: {done.stderr.strip()[-300:]}")
        done = run(base + ["--video", mp4, "--fps", str(FPS)], env)
        if done.returncode != 0:
            problems.append(f"mp4: exit {done.returncode}: {done.stderr.strip()[-400:]}")

        for path, magic, at, codec in ((gif, b"GIF89a", 0, "gif"), (mp4, b"ftyp", 4, "h264")):
            if not os.path.exists(path):
                problems.append(f"{os.path.basename(path)} was not written")
                continue
            with open(path, "rb") as f:
                head = f.read(12)
            if head[at:at + len(magic)] != magic:
                problems.append(f"{os.path.basename(path)}: starts {head!r}, not {magic!r} at {at}")
            got = probe(path)
            if got != (codec, W, H, FRAMES):
                problems.append(f"{os.path.basename(path)}: ffprobe says {got}, not "
                                f"{(codec, W, H, FRAMES)}")
            frames, distinct = distinct_below_label(path)
            if distinct < frames // 2:
                problems.append(f"{os.path.basename(path)}: only {distinct} of {frames} frames "
                                "differ below the label: the snake does not move")
            colours = first_frame_colours(path)
            if colours < 20:
                problems.append(f"{os.path.basename(path)}: the first frame is blank ({colours} "
                                "colours)")
            print(f"{os.path.basename(path)}: {os.path.getsize(path)} bytes, {got}, {distinct} "
                  f"distinct frames below the label, {colours} colours in the first")

        size = png_size(strip) if os.path.exists(strip) else None
        if size != (4 * W, H + 24):
            problems.append(f"strip.png: size {size}, not {(4 * W, H + 24)} (4 tiles and the band)")

        # The encoder fails: exit 1, its message quoted, no video, no frames left behind.
        fake = os.path.join(work, "fake")
        os.makedirs(fake)
        with open(os.path.join(fake, "ffmpeg"), "w") as f:
            f.write("#!/bin/sh\necho 'fake ffmpeg: broken on purpose' >&2\nexit 3\n")
        os.chmod(os.path.join(fake, "ffmpeg"), stat.S_IRWXU)
        broken = os.path.join(work, "broken.gif")
        done = run(base + ["--video", broken, "--fps", "1"],
                   dict(env, PATH=fake + os.pathsep + os.environ.get("PATH", "")))
        if done.returncode != 1 or "broken on purpose" not in done.stderr:
            problems.append(f"a failing ffmpeg: exit {done.returncode}, not 1 with its message: "
                            f"{done.stderr.strip()[-300:]}")
        if os.path.exists(broken):
            problems.append("a failing ffmpeg still wrote broken.gif")
        left = os.listdir(tmp)
        if left:
            problems.append(f"temporary files left in TMPDIR: {left}")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
