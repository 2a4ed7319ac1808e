#!/usr/bin/python3
"""Plots the results of an `mrcr sweep` as the paper's figures.

One row of panels per instance family (kind and exit), as in the paper's Fig. 8: on the left the
optimality ratio against n, on the right the computation time against n; one line per planner
setting (label), number of robots k and lookahead (dashed: lookahead off, as in Fig. 10). Each
point is the mean over the solved runs of that cell, the error bar one standard deviation.
Runs with separation on (docs/experiments.md "Config") are labelled "+sep", executed ones "+orca";
where runs were executed, the executed makespan's ratio (same denominator) is drawn beside the
planned one in the same colour, dotted with x markers.

The ratio is, by default (--ratio auto), makespan / T1 (the single-robot optimum, paper Sec. V)
when the runs have T1; where they do not (large n) and the sweep has k = 1 runs, it is makespan /
the same planner's makespan with one robot on the same instance (Fig. 9's "makespan as compared
with a single robot case"). Writes OUT.png and OUT.pdf.

Usage: tools/plot_results.py RESULTS.jsonl [MORE.jsonl ...] -o OUT [--ratio auto|t1|k1]
                             [--linear-time] [--title TEXT]
Needs Debian's python3-matplotlib and python3-pandas (tools/scripts/install-deps.sh --with-plot),
hence /usr/bin/python3 (the system interpreter those packages belong to) in the first line.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402


def load(paths):
    rows = []
    for path in paths:
        with open(path, encoding="utf-8") as f:
            for number, text in enumerate(f, 1):
                if not text.endswith("\n"):
                    print(f"plot_results: {path}:{number}: torn last line left out", file=sys.stderr)
                    break
                rows.append(json.loads(text))
    if not rows:
        sys.exit(f"plot_results: no results in {', '.join(paths)}")
    frame = pd.DataFrame(rows)
    if "label" not in frame:
        frame["label"] = frame["planner"]
    frame["label"] = frame["label"].fillna(frame["planner"])
    # Separated and executed runs are their own settings (as in `mrcr report`); results from
    # before these dimensions have neither column.
    if "separation" in frame:
        frame["label"] = frame["label"] + frame["separation"].map(lambda s: " +sep" if s == "on" else "")
    if "execute" in frame:
        frame["label"] = frame["label"] + frame["execute"].map(
            lambda e: f" +{e}" if isinstance(e, str) and e != "none" else "")
    # A room that is not the generator's default is its own family (as in `mrcr report`:
    # "cluttered w20 m8 e2"); results from before these dimensions have none of the columns.
    def room_suffix(row):
        suffix = ""
        size = row.get("size")
        if isinstance(size, (int, float)) and size == size and size != 10:
            suffix += f" w{size:g}"
        for key, default, tag in (("obstacles", 0, "m"), ("exit_count", 1, "e")):
            value = row.get(key)
            if isinstance(value, (int, float)) and value == value and value != default:
                suffix += f" {tag}{int(value)}"
        return suffix
    frame["kind"] = frame["kind"] + frame.apply(room_suffix, axis=1)
    # The planner's own computation time when it reported one (as `mrcr report` does).
    frame["seconds"] = [
        s.get("wall_s", w) if isinstance(s, dict) else w for s, w in zip(frame["stats"], frame["wall_s"])
    ]
    return frame


def with_ratio(frame, mode):
    solved = frame[(frame["status"] == "solved") & frame["makespan"].notna()].copy()
    ratio_t1 = solved["makespan"] / solved["T1"]
    if mode in ("k1", "auto"):
        key = ["kind", "exit", "label", "lookahead", "objects", "seed", "rep"]
        one = solved[solved["robots"] == 1][key + ["makespan"]].rename(columns={"makespan": "makespan_k1"})
        solved = solved.merge(one, on=key, how="left")
        ratio_k1 = solved["makespan"] / solved["makespan_k1"]
        ratio_t1 = solved["makespan"] / solved["T1"]
        if mode == "k1":
            solved["plot_ratio"] = ratio_k1
        else:
            solved["plot_ratio"] = ratio_t1.where(solved["T1"].notna(), ratio_k1)
    else:
        solved["plot_ratio"] = ratio_t1
    if "executed_makespan" in solved:
        executed = pd.to_numeric(solved["executed_makespan"], errors="coerce")
        solved["executed_ratio"] = solved["plot_ratio"] * executed / solved["makespan"]
    else:
        solved["executed_ratio"] = float("nan")
    return solved


def plot(frame, solved, out, ratio_label, log_time, title):
    families = sorted(frame.groupby(["kind", "exit"]).groups.keys())
    fig, axes = plt.subplots(len(families), 2, figsize=(11, 3.6 * len(families)), squeeze=False)
    styles = {}
    for row, (kind, exit_) in enumerate(families):
        cells = solved[(solved["kind"] == kind) & (solved["exit"] == exit_)]
        left, right = axes[row]
        groups = cells.groupby(["label", "robots", "lookahead"])
        for (label, k, lookahead), runs in groups:
            colour = styles.setdefault((label, k), f"C{len(styles) % 10}")
            name = f"{label}, k={k}" + ("" if lookahead else " - LH")
            line = "-" if lookahead else "--"
            stats = runs.groupby("objects").agg(ratio=("plot_ratio", "mean"), ratio_sd=("plot_ratio", "std"),
                                                executed=("executed_ratio", "mean"),
                                                executed_sd=("executed_ratio", "std"),
                                                time=("seconds", "mean"), time_sd=("seconds", "std"))
            stats = stats.fillna({"ratio_sd": 0, "executed_sd": 0, "time_sd": 0})
            has_executed = stats["executed"].notna()
            if has_executed.any():
                s = stats[has_executed]
                left.errorbar(s.index, s["executed"], yerr=s["executed_sd"], fmt="x:", color=colour,
                              capsize=3, markersize=5, label=name + " executed")
            has_ratio = stats["ratio"].notna()
            if has_ratio.any():
                s = stats[has_ratio]
                left.errorbar(s.index, s["ratio"], yerr=s["ratio_sd"], fmt="o" + line, color=colour,
                              capsize=3, markersize=4, label=name)
            right.errorbar(stats.index, stats["time"], yerr=stats["time_sd"], fmt="o" + line,
                           color=colour, capsize=3, markersize=4, label=name)
        left.set_title(f"{kind}, {exit_} exit: optimality ratio")
        left.set_xlabel("number of objects n")
        left.set_ylabel(ratio_label)
        right.set_title(f"{kind}, {exit_} exit: computation time")
        right.set_xlabel("number of objects n")
        right.set_ylabel("seconds")
        if log_time:
            right.set_yscale("log")
        for ax in (left, right):
            ax.grid(True, alpha=0.3)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=7)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(f"{out}.{ext}", dpi=150)
    print(f"plot_results: wrote {out}.png and {out}.pdf "
          f"({len(solved)} solved runs of {len(frame)}; {len(families)} families)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", help="results files (.jsonl) of mrcr sweep / merge")
    parser.add_argument("-o", "--output", required=True, help="output path without extension")
    parser.add_argument("--ratio", choices=["auto", "t1", "k1"], default="auto",
                        help="makespan / T1, / the same planner's k = 1 makespan, or T1 where known")
    parser.add_argument("--linear-time", action="store_true", help="linear, not log, time axis")
    parser.add_argument("--title", default="", help="figure title")
    args = parser.parse_args()
    frame = load(args.results)
    solved = with_ratio(frame, args.ratio)
    label = {"t1": "makespan / T1", "k1": "makespan / makespan with k = 1",
             "auto": "makespan / T1 (or / k = 1)"}[args.ratio]
    plot(frame, solved, args.output, label, not args.linear_time, args.title)


if __name__ == "__main__":
    main()
