"""The tables of the report: medians over a cell's runs (unsolved runs at the
time limit), time ratios with their bounds, and Tables I, III and IV."""
import statistics

from repro.constants import PAPER_TABLE_I, PAPER_TABLE_III


def group(rows, problem, planner):
    return [r for r in rows if r["problem"] == problem and r["planner"] == planner]


def run_time(r, limit):
    """A run's time, or its bench's time limit (read_bench) when unsolved; `limit` for rows without one."""
    return float(r["time"]) if r["solved"] == "1" else float(r.get("limit", limit))


def cell(runs, limit):
    """'solved/n, median s (min-max), median nodes' with unsolved runs at the limit."""
    if not runs:
        return "-", "-"
    times = [run_time(r, limit) for r in runs]
    solved = sum(r["solved"] == "1" for r in runs)
    med = statistics.median(times)
    nodes = statistics.median(int(r["nodes"]) for r in runs)
    prefix = "> " if solved * 2 <= len(runs) else ""  # the median is an unsolved run
    return f"{solved}/{len(runs)}, {prefix}{med:.1f} s", f"{nodes:,.0f}"


def median_time(runs, limit):
    return statistics.median(run_time(r, limit) for r in runs)


def median_unsolved(runs):
    return sum(r["solved"] == "1" for r in runs) * 2 <= len(runs)


def speedup(ours, baseline, limit):
    """baseline's median time over ours, unsolved runs at the limit: '>= ' when only the baseline's median is
    an unsolved run (a lower bound), '<= ' when only ours is (an upper bound), no number when both are."""
    if not ours or not baseline:
        return "-"
    a, b = median_time(ours, limit), median_time(baseline, limit)
    if median_unsolved(baseline) and not median_unsolved(ours) and b < a:
        return f"unsolved in {b:g} s"  # a shorter limit than our time (alpha 1.0): no bound worth the name
    if median_unsolved(ours):
        return "none (neither solved)" if median_unsolved(baseline) else "&le; " + ratio(a, b)
    return ("&ge; " if median_unsolved(baseline) else "") + ratio(a, b)


def ratio(a, b):
    if not a > 0:
        return "-"
    return f"{b / a:.1f}x" if b / a >= 0.95 else f"{b / a:.2g}x"


def paper_ratio(paper):
    """The paper's basic RRT / RRRT from its Table I column."""
    t_rrrt = float(PAPER_TABLE_I[paper][0].replace(",", ""))
    t_rrt = float(PAPER_TABLE_I[paper][2].replace(",", "").replace("> ", ""))
    return ("&ge; " if PAPER_TABLE_I[paper][2].startswith(">") else "") + ratio(t_rrrt, t_rrt)


def table_i(rows, planners, limit, cols):
    lines = ["| | " + " | ".join(c[1] for c in cols) + " |", "|---" * (len(cols) + 1) + "|"]
    for pl in planners:
        cells = [cell(group(rows, c[0], pl), limit) for c in cols]
        lines.append(f"| {pl}: solved, median time | " + " | ".join(c[0] for c in cells) + " |")
        lines.append(f"| {pl}: median nodes | " + " | ".join(c[1] for c in cells) + " |")
    lines.append("| paper RRRT: time, nodes | " + " | ".join(
        f"{PAPER_TABLE_I[c[2]][0]} s, {PAPER_TABLE_I[c[2]][1]}" if c[2] else "-" for c in cols) + " |")
    lines.append("| paper basic RRT: time, nodes | " + " | ".join(
        f"{PAPER_TABLE_I[c[2]][2]} s, {PAPER_TABLE_I[c[2]][3]}" if c[2] else "-" for c in cols) + " |")
    speed = [speedup(group(rows, c[0], "rrrt"), group(rows, c[0], "rrt"), limit) for c in cols]
    lines.append("| **basic RRT / RRRT median time (ours)** | " + " | ".join(f"**{x}**" for x in speed) + " |")
    lines.append("| basic RRT / RRRT (paper) | " + " | ".join(paper_ratio(c[2]) if c[2] else "-" for c in cols) + " |")
    for pl in planners:
        if pl.startswith("omplapp:"):
            speed = [speedup(group(rows, c[0], "rrrt"), group(rows, c[0], pl), limit) for c in cols]
            lines.append(f"| {pl} (OMPL.app baseline) / RRRT median time | " + " | ".join(speed) + " |")
    return "\n".join(lines)


def table_iii(rows, cols):
    """RRRT's breakdown, means over its solved runs; the paper's beside."""
    def mean(runs, key):
        return statistics.mean(float(r["stats"].get(key, 0)) for r in runs) if runs else 0.0

    header = "| | " + " | ".join(f"{c[1]}: ours | paper" for c in cols) + " |"
    lines = [header, "|---" * (2 * len(cols) + 1) + "|"]
    solved = {c[0]: [r for r in group(rows, c[0], "rrrt") if r["solved"] == "1" and r["stats"]] for c in cols}
    spec = [("t_all (s)", lambda s: mean(s, "time"), lambda p: p[0], "{:.2f}")]
    # label, our time and count keys, the paper's time and count positions, per-call format
    for name, t_key, n_key, t_at, n_at, fmt in (
            ("retraction", "retraction_time", "retraction_count", 1, 2, "{:.3f}"),
            ("linking", "linking_time", "linking_count", 3, 4, "{:.3f}"),
            ("cd", "collision_time", "collision_queries", 5, 6, "{:.4f}")):
        spec += [
            (f"t_{name} (s)", lambda s, k=t_key: mean(s, k), lambda p, a=t_at: p[a], "{:.2f}"),
            (f"# {name}", lambda s, k=n_key: mean(s, k), lambda p, a=n_at: p[a], "{:,.0f}"),
            (f"t per {name} (ms)", lambda s, k=t_key, n=n_key: 1e3 * mean(s, k) / max(1, mean(s, n)),
             lambda p, a=t_at, b=n_at: 1e3 * p[a] / p[b], fmt),
            (f"t_{name} / t_all", lambda s, k=t_key: mean(s, k) / max(1e-12, mean(s, "time")),
             lambda p, a=t_at: p[a] / p[0], "{:.1%}"),
        ]
    spec += [
        ("t_contact (s)", lambda s: mean(s, "contact_time"), lambda p: p[7], "{:.2f}"),
        ("# contact", lambda s: mean(s, "contact_queries"), None, "{:,.0f}"),
        ("t_certify (s, ours only)", lambda s: mean(s, "certification_time"), None, "{:.2f}"),
        ("t_nearest (s, ours only)", lambda s: mean(s, "nearest_time"), None, "{:.2f}"),
    ]
    for label, ours, paper, fmt in spec:
        cells = []
        for c in cols:
            cells.append(fmt.format(ours(solved[c[0]])) if solved[c[0]] else "-")
            cells.append(fmt.format(paper(PAPER_TABLE_III[c[2]])) if paper and c[2] else "-")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    lines.append("| RRRT runs averaged (solved) | " +
                 " | ".join(f"{len(solved[c[0]])} | {'not stated' if c[2] else '-'}" for c in cols) + " |")
    return "\n".join(lines)


def sweep_table(rows, limit, name, label, values, paper_rrt=None, paper_rrrt=None):
    """Table IV's layout for one scene over one parameter: problems NAME-VALUE, basic RRT and RRRT."""
    lines = [f"| {label} | " + " | ".join(values) + " |", "|---" * (len(values) + 1) + "|"]
    for pl, who in (("rrt", "basic RRT"), ("rrrt", "RRRT")):
        cells = [cell(group(rows, f"{name}-{v}", pl), limit) for v in values]
        lines.append(f"| {who}: solved, median time | " + " | ".join(c[0] for c in cells) + " |")
        lines.append(f"| {who}: median nodes | " + " | ".join(c[1] for c in cells) + " |")
    if paper_rrt:
        lines.append("| paper basic RRT (s) | " + " | ".join(paper_rrt) + " |")
        lines.append("| paper RRRT (s) | " + " | ".join(paper_rrrt) + " |")
    speed = [speedup(group(rows, f"{name}-{v}", "rrrt"), group(rows, f"{name}-{v}", "rrt"), limit) for v in values]
    lines.append("| **basic RRT / RRRT (ours)** | " + " | ".join(f"**{x}**" for x in speed) + " |")
    return "\n".join(lines)
