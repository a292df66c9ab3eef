"""What the results pages' generators (results.py, validation.py) share: the
problems they run (every .cfg of the OMPL.app data folder and the generated
benchmark scenes of the build, by name) and how they write a page."""
import os
import sys

from repro.constants import GENERATED


def find_problems(args, tool, skip=()):
    """{name: cfg} from args.omplapp (less the stems in `skip`) and the scenes
    folder (args.scenes, default scenes/ of args.rrrt's build), narrowed to
    args.problems (comma-separated) when given; exits naming `tool` on an
    unknown name or when nothing is found."""
    scenes = args.scenes or os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(args.rrrt))), "scenes")
    found = {}
    if os.path.isdir(args.omplapp):
        for name in sorted(os.listdir(args.omplapp)):
            stem = name[:-4]
            if name.endswith(".cfg") and stem not in skip:
                found[stem] = os.path.join(args.omplapp, name)
    for name in GENERATED:
        cfg = os.path.join(scenes, name, name + ".cfg")
        if os.path.exists(cfg):
            found["generated " + name if name in found else name] = cfg
    if args.problems:
        wanted = args.problems.split(",")
        unknown = [w for w in wanted if w not in found]
        if unknown:
            sys.exit(f"{tool}: unknown problem(s) {', '.join(unknown)} (known: {', '.join(found)})")
        found = {w: found[w] for w in wanted}
    if not found:
        sys.exit(f"{tool}: no problems found in {args.omplapp} or {scenes}")
    return found


def write_atomically(path, text):
    """Writes `text` to `path` through a temporary file: nothing half-written."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
