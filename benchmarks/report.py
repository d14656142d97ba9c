#!/usr/bin/env python3
"""Markdown tables for docs/performance.md from the JSON of peers.py and accuracy.py.

    python benchmarks/peers.py --json peers.json
    python benchmarks/accuracy.py --seqs all --json accuracy.json
    python benchmarks/report.py peers.json accuracy.json
    python benchmarks/report.py peers.json accuracy.json --into docs/performance.md
    python benchmarks/report.py peers1.json peers2.json peers3.json accuracy.json   # runs combined

Several peers runs (every argument but the last) are combined cell by cell: each time is the
median of the runs' times, and the ratios are those of the medians.  On a shared VM the
machine's state changes over minutes (one run's allocating calls may pay twice the page-fault
cost of the next); the median of independent runs is less at its mercy than any one of them.

With ``--into`` the tables replace what stands between the markers ``<!-- machine -->``,
``<!-- opcounts -->`` (from ``symquat.codegen.op_counts()``), ``<!-- timing -->``, ``<!-- accuracy -->`` and their closing ``<!-- /… -->`` in that file;
the prose around them is left alone (it must be re-read against the new numbers).
"""

from __future__ import annotations

import copy
import json
import re
import statistics
import sys
from pathlib import Path

TIME_COLS = ["scipy", "quaternion", "quaternionic", "textbook", "symquat", "symquat out=",
             "symquat C", "copy loop", "libm floor"]


def fmt(x):
    return "—" if x is None else (f"{x:.0f}" if x >= 100 else f"{x:.1f}" if x >= 10 else f"{x:.2f}")


#: (label, functions, SymForce, how) of the op-count table; counts come from the generator
OPS_ROWS = [
    ("product `quat_mul`", ["quat_mul"], "28", "eq9 as derived: 16 ×, 12 ±"),
    ("quaternion → matrix `quat_to_matrix`", ["quat_to_matrix"], "28",
     "homogeneous (rotation-coordinates): squares, their shared sums, 2λk and 6 products named once"),
    ("matrix → quaternion `matrix_to_quat`", ["matrix_to_quat"], "107 (branchless)",
     "largest-pivot selection, then one branch"),
    ("rotate a vector `quat_rotate`", ["quat_rotate"], "43 (33 for a cross-product form)",
     "the homogeneous matrix times v"),
    ("Euler → quaternion, symmetric (ZXZ, …)", "euler_sym", "25 (17 factored)", "half-angle sum and difference"),
    ("Euler → quaternion, asymmetric (XYZ, …)", "euler_asym", "25", "shared products named once"),
    ("axis-angle → quaternion", ["axis_angle_to_quat"], "6",
     "trig form (the numpy form: 10, one tan instead of sin and cos)"),
    ("quaternion → axis-angle", ["quat_to_axis_angle"], "—",
     "atan2, no arccos; where \\|λ\\|² under- or overflows, the vector part scaled by max \\|λk\\| first"),
    ("conjugate / norm", ["quat_conj", "quat_norm"], "—", "eq11 / eq12"),
    ("inverse `quat_inv`", ["quat_inv"], "—",
     "eq13: q̄ r, r = 1/\\|q\\| once (numpy: x / ((x∘x) @ W)); where \\|q\\| under- or overflows, "
     "q scaled by max \\|q_k\\| first"),
    ("quaternion → Euler, symmetric", "to_euler_sym", "—",
     "atan2 forms; rare branches: gimbal lock, and q/max\\|q_k\\| where the squares under- or overflow"),
    ("quaternion → Euler, asymmetric", "to_euler_asym", "—",
     "atan2 of products of the linear forms (1 ± i_j)∘Λ; rare branches: gimbal lock, and q/max\\|q_k\\| "
     "where the squares under- or overflow"),
    ("quaternion → 2×2 complex matrix", ["quat_to_complex_matrix"], "—", "numpy only"),
]


def opcounts() -> str:
    """The op-count table, from ``symquat.codegen.op_counts()`` (needs the package importable)."""
    from symquat.codegen import op_counts
    from symquat.codegen.lower import lower
    from symquat.codegen.spec import functions

    oc = op_counts()
    # functions with rare branches: the common case apart (op_counts() adds the longest one)
    common = {}
    for f in functions():
        prog = lower(f)
        if prog.body is not None and prog.guards:
            common[f.name] = prog.body.ops

    def family(kind):
        names = [k for k in oc if ("_fixed" not in k)]
        if kind.startswith("euler"):
            names = [k for k in names if k.startswith("euler_")]
            seq = lambda k: k.split("_")[1]
        else:
            names = [k for k in names if k.startswith("quat_to_euler_")]
            seq = lambda k: k.split("_")[3]
        sym = kind.endswith("_sym")
        return [k for k in names if (seq(k)[0] == seq(k)[2]) == sym]

    lines = ["| function | symquat (per call) | SymForce | how |", "|---|---:|---:|---|"]
    for label, names, symforce, how in OPS_ROWS:
        names = family(names) if isinstance(names, str) else names
        per = [oc[k][0] for k in names]
        allb = [oc[k][1] for k in names]

        def span(xs):
            if "/" in label:  # different functions in one row
                return " / ".join(map(str, xs))
            return str(xs[0]) if min(xs) == max(xs) else f"{min(xs)}–{max(xs)}"

        if all(k in common for k in names):
            cell = (f"**{span([common[k] for k in names])}** in the common case ({span(per)} where a "
                    f"rare branch runs, {span(allb)} in all branches)")
        else:
            cell = f"**{span(per)}**" + (f" ({span(allb)} in all branches)" if allb != per else "")
        lines.append(f"| {label} | {cell} | {symforce} | {how} |")
    return "\n".join(lines)


def combine(runs: list) -> dict:
    """One peers result from several runs of the same ops: the median time of each cell, the
    ratios recomputed from the medians (as peers.py computes them), the runs listed."""
    if len(runs) == 1:
        return runs[0]
    names = [r["op"] for r in runs[0]["ops"]]
    if any([r["op"] for r in run["ops"]] != names for run in runs[1:]):
        raise SystemExit("report: the peers runs time different ops; combine runs of one version")
    out = copy.deepcopy(runs[0])
    med = statistics.median
    out["triad_gbs"] = med([run["triad_gbs"] for run in runs])
    for k, row in enumerate(out["ops"]):
        cells = [run["ops"][k] for run in runs]
        ms = {c: med([r["ms_per_1e6"][c] for r in cells if c in r["ms_per_1e6"]])
              for c in row["ms_per_1e6"]}
        row["ms_per_1e6"] = ms
        # the bytes moved at the median bandwidth, as peers.py computes its floor
        row["floor_ms"] = row["moved"] * 1e6 / (out["triad_gbs"] * 1e9) * 1e3 if row["moved"] else None
        plain = ms.get("symquat")
        row["speedup_vs_scipy"] = ms["scipy"] / plain if plain and "scipy" in ms else None
        row["speedup_vs_textbook"] = ms["textbook"] / plain if plain and "textbook" in ms else None
        row["c_percent_of_copy"] = (100 * ms["copy loop"] / ms["symquat C"]
                                    if "symquat C" in ms and "copy loop" in ms else None)
    out["runs"] = [{"time": run["machine"].get("time", "?"), "triad_gbs": run["triad_gbs"],
                    "load_before": run["load_before"], "load_after": run["load_after"]} for run in runs]
    return out


def machine(peers: dict) -> str:
    m = peers["machine"]
    if "runs" in peers:
        runs = peers["runs"]
        return (f"**Median of {len(runs)} runs on {m['date']}** (each cell the median of the runs' "
                f"times, the ratios those of the medians; runs at "
                + ", ".join(r["time"] for r in runs)
                + f") on {m['cpu']}, {m['cores']} cores (a KVM guest), one thread "
                f"({peers['pinned']}); load average before each run: "
                + "; ".join(r["load_before"] for r in runs)
                + f". Python {m['python']}, numpy {m['numpy']}, scipy {m.get('scipy', '—')}, "
                f"numpy-quaternion {m.get('quaternion', '—')}, quaternionic "
                f"{m.get('quaternionic', '—')}, mpmath; C: {m['cc']}, `{m['cflags']}`. "
                f"N = {peers['n']:,} elements per call, in each run the median of "
                f"{peers['repeat']} calls after one warm-up, each timed call right after an "
                f"untimed call of the same column. STREAM-like triad, {peers['triad_mb']} MB per "
                f"array, after each run: " + " / ".join(f"{r['triad_gbs']:.1f}" for r in runs)
                + f" GB/s; the floors use the median, **{peers['triad_gbs']:.1f} GB/s**.")
    return (f"**Run of {m['date']}** on {m['cpu']}, {m['cores']} cores (a KVM guest), one thread "
            f"({peers['pinned']}); load average before/after the timing run: {peers['load_before']} / "
            f"{peers['load_after']}. Python {m['python']}, "
            f"numpy {m['numpy']}, scipy {m.get('scipy', '—')}, numpy-quaternion "
            f"{m.get('quaternion', '—')}, quaternionic {m.get('quaternionic', '—')}, mpmath; "
            f"C: {m['cc']}, `{m['cflags']}`. N = {peers['n']:,} elements per call, median of "
            f"{peers['repeat']} calls after one warm-up, each timed call right after an untimed "
            f"call of the same column. STREAM-like triad, {peers['triad_mb']} MB "
            f"per array, before / after the timing run: "
            + " / ".join(f"{x:.1f}" for x in peers.get("triad_gbs_before_after", [peers["triad_gbs"]]))
            + f" GB/s; the floors use **{peers['triad_gbs']:.1f} GB/s**.")


def timing(peers: dict) -> str:
    lines = []
    cols = [c for c in TIME_COLS if any(c in r["ms_per_1e6"] for r in peers["ops"])]
    head = ["ms per 10⁶", "B/elem", "memory floor"] + cols + ["vs scipy", "vs textbook", "C / copy"]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|---|" + "---:|" * (len(head) - 1))
    for r in peers["ops"]:
        ms = r["ms_per_1e6"]
        cells = [r["op"], str(r["moved"] or "—"), fmt(r["floor_ms"])] + [fmt(ms.get(c)) for c in cols]
        # two decimals: a ratio of 2.97 must not read as a met 3.0× target
        cells += [f"{r['speedup_vs_scipy']:.2f}×" if r["speedup_vs_scipy"] else "—",
                  f"{r['speedup_vs_textbook']:.2f}×" if r["speedup_vs_textbook"] else "—",
                  f"{r['c_percent_of_copy']:.0f} %" if r["c_percent_of_copy"] else "—"]
        lines.append("| " + " | ".join(cells) + " |")
    extra = [(r["op"], c, t) for r in peers["ops"] for c, t in r["ms_per_1e6"].items() if c not in TIME_COLS]
    for op, col, t in extra:
        lines.append(f"\n{op}: {col} {t:.0f} ms.")
    return "\n".join(lines)


def _cell(s):
    if s is None:
        return "—"
    mark = " ⚠" if s["max"] > 4 else ""
    return f"{s['max']:.3g} ({s['p99']:.3g}){mark}"


def accuracy(acc: dict) -> str:
    names = []
    for row in acc["results"]:
        for c in row["candidates"]:
            if c not in names:
                names.append(c)
    lines = ["| function | output | " + " | ".join(f"{c}: max (p99)" for c in names) + " |",
             "|---|---|" + "---:|" * len(names)]
    # the Euler families: the worst over their sequences, with the sequence named
    groups: dict[str, list] = {}
    order = []
    for row in acc["results"]:
        fam, _, seq = row["function"].partition(" ")
        if seq and fam in ("euler_to_quat", "quat_to_euler"):
            proper = seq[0].lower() == seq[2].lower()
            key = f"{fam} ({'symmetric' if proper else 'asymmetric'}, {'turned' if seq.isupper() else 'fixed'} axes)"
        else:
            key = row["function"]
        if key not in groups:
            groups[key] = []
            order.append(key)
        groups[key].append(row)
    for key in order:
        rows = groups[key]
        outs = []
        for row in rows:
            for c in row["candidates"].values():
                for o in c.get("summary", {}):
                    if o not in outs:
                        outs.append(o)
        for out in outs:
            cells = []
            for cname in names:
                best = None
                for row in rows:
                    c = row["candidates"].get(cname)
                    s = c.get("summary", {}).get(out) if c else None
                    if s is not None and (best is None or s["max"] > best["max"]):
                        best = s
                cells.append(_cell(best))
            lines.append(f"| {key} | {out if out != 'out' else ''} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv) -> int:
    into = None
    if "--into" in argv:
        k = argv.index("--into")
        into = Path(argv[k + 1])
        argv = argv[:k] + argv[k + 2:]
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    runs = [json.loads(Path(a).read_text()) for a in argv[:-1]]
    peers, acc = combine(runs), json.loads(Path(argv[-1]).read_text())
    blocks = {"machine": machine(peers), "opcounts": opcounts(), "timing": timing(peers),
              "accuracy": accuracy(acc)}
    if into is None:
        print("\n\n".join(blocks.values()))
        return 0
    text = into.read_text(encoding="utf-8")
    for name, block in blocks.items():
        pattern = re.compile(rf"(<!-- {name} -->\n).*?(<!-- /{name} -->)", re.S)
        if not pattern.search(text):
            print(f"report: no <!-- {name} --> markers in {into}", file=sys.stderr)
            return 1
        text = pattern.sub(lambda m: m.group(1) + block + "\n" + m.group(2), text)
    into.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
