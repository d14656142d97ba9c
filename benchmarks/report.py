#!/usr/bin/env python3
"""Markdown tables for docs/performance.md from the JSON of peers.py and accuracy.py.

    python benchmarks/peers.py --json peers.json
    python benchmarks/accuracy.py --seqs all --json accuracy.json
    python benchmarks/report.py peers.json accuracy.json
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

TIME_COLS = ["scipy", "quaternion", "quaternionic", "textbook", "symquat", "symquat out=",
             "symquat C", "copy loop"]


def fmt(x):
    return "—" if x is None else (f"{x:.0f}" if x >= 100 else f"{x:.1f}" if x >= 10 else f"{x:.2f}")


def timing(peers: dict) -> str:
    m = peers["machine"]
    lines = [f"Run of {m['date']}: {m['cpu']}, {m['cores']} cores, one thread ({peers['pinned']}), "
             f"N = {peers['n']:,}, median of {peers['repeat']}; load average before/after "
             f"{peers['load_before']} / {peers['load_after']}.  Python {m['python']}, numpy {m['numpy']}, "
             f"scipy {m.get('scipy', '—')}, numpy-quaternion {m.get('quaternion', '—')}, "
             f"quaternionic {m.get('quaternionic', '—')}; C: {m['cc']}, `{m['cflags']}`.  "
             f"Triad ({peers['triad_mb']} MB per array): {peers['triad_gbs']:.1f} GB/s.", ""]
    cols = [c for c in TIME_COLS if any(c in r["ms_per_1e6"] for r in peers["ops"])]
    head = ["ms per 10⁶", "B/elem", "floor"] + cols + ["vs scipy", "vs textbook", "C / copy"]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|---|" + "---:|" * (len(head) - 1))
    for r in peers["ops"]:
        ms = r["ms_per_1e6"]
        cells = [r["op"], str(r["moved"] or "—"), fmt(r["floor_ms"])] + [fmt(ms.get(c)) for c in cols]
        cells += [f"{r['speedup_vs_scipy']:.1f}×" if r["speedup_vs_scipy"] else "—",
                  f"{r['speedup_vs_textbook']:.1f}×" if r["speedup_vs_textbook"] else "—",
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
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    peers, acc = (json.loads(Path(a).read_text()) for a in argv)
    print(timing(peers))
    print()
    print(accuracy(acc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
