"""The settings of the reproduction: the scenes and their sweeps, Table I's
alpha columns, and the paper's own numbers."""
import os

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # papers/
ROOT = os.path.dirname(HERE)

SCALES = ["0.80", "0.85", "0.90", "0.91", "0.92", "0.93", "0.94", "0.95"]
# The clearance sweeps (scene units), widest first like Table IV's scales; the
# generators' defaults (0.025, the notch's per-side clearance) are among them.
CLEARANCES = ["0.2", "0.1", "0.05", "0.025", "0.01"]
SWEEPS = ["torus", "flange"]
GENERATED = ["notch", "torus", "flange", "alpha"]
# OMPL.app's alpha puzzles: 1.0 is the paper's (Yamrom's) puzzle, 1.5 its easier version.
OMPLAPP_ALPHAS = ["alpha-1.0", "alpha-1.5"]
DEFAULT_OMPLAPP = os.path.join(os.path.dirname(ROOT), "shared", "datasets", "omplapp")
# Table I's alpha 1.0 column: these planners get --alpha-time-limit (the paper's
# RRRT took by far the longest there), the others the table's own limit.
ALPHA_LONG = "alpha-1.0"
LONG_PLANNERS = ["rrrt", "rrt", "birrrt"]

# The paper's numbers (2.8 GHz PC, 2008), from its Tables I, III and IV.
PAPER_TABLE_I = {  # problem: (RRRT s, RRRT nodes, RRT s, RRT nodes); ">" = not solved
    "notch": ("25.4", "1,401", "> 1,232.2", "> 105,987"),
    "torus": ("44.9", "1,471", "4,920.9", "43,512"),
    "flange": ("25.0", "119", "680.1", "9,5xx (garbled in the text)"),
    "alpha": ("4,130.5", "103,121", "> 40,747.1", "> 282,197"),
}
PAPER_TABLE_III = {  # t_all, t_retr, #retr, t_link, #link, t_cd, #cd, t_contact
    "notch": (25.4, 11.0, 625, 14.2, 1587, 18.5, 91958, 0.9),
    "torus": (44.9, 22.1, 1203, 18.9, 2920, 32.1, 133580, 2.0),
    "flange": (25.0, 16.1, 232, 6.6, 303, 19.3, 20794, 2.9),
    "alpha": (4130.5, 2655.8, 61650, 1343.1, 164242, 3273.0, 14453046, 479.2),
}
PAPER_TABLE_IV_RRT = ["11.6", "31.2", "120.8", "143.4", "184.7", "292.7", "306.3", "> 1,232.2"]
PAPER_TABLE_IV_RRRT = ["6.6", "7.0", "9.4", "14.0", "8.1", "26.1", "23.6", "25.4"]


def table_i_columns(omplapp_dir):
    """Table I's columns: (problem name in the bench rows, heading, the paper's column or None, cfg or None).
    The cfg of a generated scene is filled in by run_all."""
    cols = [("notch", "notch 0.95", "notch", None), ("torus", "torus", "torus", None),
            ("flange", "flange", "flange", None)]
    if omplapp_dir:
        cols.append(("alpha-1.0", "alpha 1.0 (OMPL.app)", "alpha", os.path.join(omplapp_dir, "alpha-1.0.cfg")))
        cols.append(("alpha-1.5", "alpha 1.5 (OMPL.app, easier)", None, os.path.join(omplapp_dir, "alpha-1.5.cfg")))
    cols.append(("alpha", "alpha (ours, generated)", "alpha", None))
    return cols
