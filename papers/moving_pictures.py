#!/usr/bin/python3
"""Measures the moving pictures and writes their figures and numbers: the
time to draw and encode a video frame (`rrrt render --animate`) and the
frame rate of the 3D page (`rrrt view`) in headless Chromium (its
requestAnimationFrame count, `?bench=S`), for the generated notch scene and
a 40,000-triangle OMPL.app scene; the section of docs/pictures.md between
its markers; the README's stills (a video frame, a screenshot of the page:
papers/figures/animation-frame.png, papers/figures/viewer.png); and the
example page out/pictures/notch.html the docs link to.

The OMPL.app problems hold no scene near 40,000 triangles (the largest,
bugtrap, has 5,212), so the large scene is bugtrap's environment tiled 8
times along x (41,696 triangles) with bugtrap's robot, written into the work
folder (out/pictures/, never committed); its "path" is the straight motion
from start to goal, which collides: drawing does not care.

usage: /usr/bin/python3 papers/moving_pictures.py [--rrrt build/apps/rrrt] [--omplapp DIR]
         [--work out/pictures] [--page docs/pictures.md] [--figures papers/figures] [--quiet]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
from datetime import datetime, timezone

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import headless_chromium  # noqa: E402
from repro.runs import machine, revision  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BEGIN = "<!-- pictures:begin (written by papers/moving_pictures.py) -->"
END = "<!-- pictures:end -->"
TILES = 8
VIEW_SIZE = (1280, 720)
BENCH_SECONDS = 5


def run(args, cmd):
    if not args.quiet:
        print("$", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"moving_pictures: {' '.join(cmd)} failed ({r.returncode})\n{r.stderr}")
    return r.stdout


def tiled_bugtrap(args, folder):
    """bugtrap's environment tiled TILES times along x, as an OBJ, and its problem file; returns the cfg."""
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(args.rrrt)), "python"))
    import numpy as np
    import rrrt
    env = rrrt.load_mesh(os.path.join(args.omplapp, "bugtrap_env.dae"))
    v, f = np.asarray(env.vertices), np.asarray(env.faces)
    step = 1.05 * (v[:, 0].max() - v[:, 0].min())
    obj = os.path.join(folder, "bugtrap_x8_env.obj")
    with open(obj, "w") as out:
        for k in range(TILES):
            for x, y, z in v:
                out.write(f"v {x + k * step:.9g} {y:.9g} {z:.9g}\n")
        for k in range(TILES):
            for a, b, c in f + 1 + k * len(v):
                out.write(f"f {a} {b} {c}\n")
    text = open(os.path.join(args.omplapp, "bugtrap.cfg")).read().split("[benchmark]")[0]
    text = text.replace("name = bugtrap", "name = bugtrap-x8")
    text = re.sub(r"^robot = .*$", "robot = " + os.path.join(os.path.abspath(args.omplapp), "bugtrap_robot.dae"),
                  text, flags=re.M)
    text = re.sub(r"^world = .*$", "world = bugtrap_x8_env.obj", text, flags=re.M)
    cfg = os.path.join(folder, "bugtrap-x8.cfg")
    with open(cfg, "w") as out:
        out.write(text)
    problem = rrrt.load_problem(cfg)
    path = os.path.join(folder, "bugtrap-x8.path")
    rrrt.save_path(np.array([problem.start, problem.goal]), path)
    return cfg, path, sum(len(o.faces) for o in problem.scene.obstacles) + len(problem.scene.robot.faces)


def video(args, cfg, extra, out):
    """`rrrt render --animate` and its report: (frames, ms drawn, ms encoded)."""
    line = run(args, [args.rrrt, "render", cfg, *extra, "--animate", out])
    m = re.search(r"(\d+) frames at .* ([\d.]+) ms a frame drawn, ([\d.]+) ms encoded", line)
    if not m:
        sys.exit(f"moving_pictures: no timing in {line!r}")
    return int(m.group(1)), float(m.group(2)), float(m.group(3))


def viewer_fps(browser, page, options=""):
    browser.open("file://" + os.path.abspath(page) + f"?bench={BENCH_SECONDS}{options}")
    return browser.wait_for("window.rrrtBench", BENCH_SECONDS + 120)


def measure(args):
    checkout = revision()  # before anything is written
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    run(args, [args.rrrt, "datasets", "generate", "notch", "--out", os.path.join(work, "notch"), "--quiet"])
    notch = os.path.join(work, "notch", "notch.cfg")
    notch_path, notch_tree = os.path.join(work, "notch.path"), os.path.join(work, "notch.tree")
    plan = run(args, [args.rrrt, "plan", notch, "--seed", "1", "--quiet", "--path-out", notch_path,
                      "--tree-out", notch_tree]).strip()
    big, big_path, big_triangles = tiled_bugtrap(args, work)

    rows = []
    notch_args = ["--path", notch_path, "--tree", notch_tree, "--grow", "--translucent"]
    for name, cfg, extra, seconds, fps in [
            ("notch (path and tree)", notch, notch_args, 10, 30),
            (f"bugtrap x{TILES} (path)", big, ["--path", big_path, "--up", "y"], 2, 15)]:
        for size, supersample in [("1280x720", "3"), ("640x480", "1")]:
            out = os.path.join(work, re.sub(r"\W+", "-", name) + size + ".mp4")
            frames, drawn, encoded = video(args, cfg, [*extra, "--size", size, "--supersample", supersample,
                                                       "--duration", str(seconds), "--fps", str(fps),
                                                       "--orbit", "30"], out)
            rows.append((name, f"{size}, supersample {supersample}", frames, drawn, encoded))
    # The README's video still: a frame of the notch video, decoded back by ffmpeg.
    os.makedirs(args.figures, exist_ok=True)
    notch_video = os.path.join(work, "notch-path-and-tree-1280x720.mp4")
    run(args, ["ffmpeg", "-v", "error", "-y", "-i", notch_video, "-vf", "select=eq(n\\,225),scale=800:-2",
               "-vframes", "1", os.path.join(args.figures, "animation-frame.png")])

    pages = {"notch": os.path.join(work, "notch.html"), "big": os.path.join(work, "bugtrap-x8.html")}
    run(args, [args.rrrt, "view", notch, "--path", notch_path, "--tree", notch_tree, "--translucent",
               "--out", pages["notch"]])
    run(args, [args.rrrt, "view", big, "--path", big_path, "--up", "y", "--out", pages["big"]])
    with headless_chromium.Browser(*VIEW_SIZE) as browser:
        browser.open("file://" + pages["notch"] + "#t=0.45")
        browser.wait_for("window.rrrtViewer && window.rrrtViewer.ready")
        browser.screenshot(os.path.join(args.figures, "viewer.png"))
        fps = {key: (viewer_fps(browser, page), viewer_fps(browser, page, "&aa=0")) for key, page in pages.items()}
    version = run(args, [args.rrrt, "--version"]).splitlines()[0]
    return {"rows": rows, "fps": fps, "plan": plan, "big_triangles": big_triangles, "version": version,
            "checkout": checkout}


def section(m):
    lines = [BEGIN, "",
             f"Measured by `/usr/bin/python3 papers/moving_pictures.py` on {datetime.now(timezone.utc):%Y-%m-%d}, "
             f"checkout {m['checkout']} ({m['version']}), on {machine()}; "
             "software rendering throughout (OSMesa's llvmpipe for videos, Chromium's SwiftShader for the page), "
             "while other work shared the machine.", "",
             f"Notch: `{m['plan']}`; the video replays the tree's growth, then the path. "
             f"bugtrap x{TILES}: {m['big_triangles']} triangles (robot and obstacles).", "",
             "| scene | video frame | frames | ms a frame drawn | ms a frame encoded (H.264) |",
             "| --- | --- | --- | --- | --- |"]
    for name, size, frames, drawn, encoded in m["rows"]:
        lines.append(f"| {name} | {size} | {frames} | {drawn:.1f} | {encoded:.2f} |")
    lines += ["", f"Frames per second of the page, {VIEW_SIZE[0]}x{VIEW_SIZE[1]}, the camera turning for "
              f"{BENCH_SECONDS} s (`?bench={BENCH_SECONDS}`), antialiased (the default) and not (`&aa=0`):", "",
              "| page (`rrrt view`) | triangles | frames per second | without antialiasing |",
              "| --- | --- | --- | --- |"]
    for key, name in [("notch", "notch (path and tree)"), ("big", f"bugtrap x{TILES} (path)")]:
        aa, plain = m["fps"][key]
        lines.append(f"| {name} | {aa['triangles']} | {aa['fps']:.1f} ({aa['frames']} frames) | "
                     f"{plain['fps']:.1f} ({plain['frames']} frames) |")
    return "\n".join(lines + ["", END])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rrrt", default=os.path.join(ROOT, "build", "apps", "rrrt"))
    p.add_argument("--omplapp", default=os.path.join(os.path.dirname(ROOT), "shared", "datasets", "omplapp"))
    p.add_argument("--work", default=os.path.join(ROOT, "out", "pictures"))
    p.add_argument("--page", default=os.path.join(ROOT, "docs", "pictures.md"))
    p.add_argument("--figures", default=os.path.join(HERE, "figures"))
    p.add_argument("--quiet", action="store_true")
    args = p.parse_args()
    if not os.path.exists(os.path.join(args.omplapp, "bugtrap.cfg")):
        sys.exit(f"moving_pictures: {args.omplapp}/bugtrap.cfg not found (the OMPL.app problems, ../shared)")
    if not shutil.which("ffmpeg") or not headless_chromium.chromium_program():
        sys.exit("moving_pictures: needs ffmpeg and chromium (Debian packages ffmpeg, chromium)")
    text = open(args.page).read()
    if BEGIN not in text or END not in text:
        sys.exit(f"moving_pictures: {args.page} has no {BEGIN} ... {END} section")
    new = section(measure(args))
    text = text[:text.index(BEGIN)] + new + text[text.index(END) + len(END):]
    with open(args.page + ".tmp", "w") as f:
        f.write(text)
    os.replace(args.page + ".tmp", args.page)
    print(new)


if __name__ == "__main__":
    main()
