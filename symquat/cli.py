"""The ``symquat`` command (also ``python -m symquat``): ``symquat verify`` and ``symquat codegen``.

Misuse gets one line on stderr and exit status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not argparse's usage block
        self.exit(2, f"{self.prog}: error: {message}\n")


class UsageError(Exception):
    """Bad use of the command line: reported as one line, exit 2."""


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="symquat", description="Rederive, verify and code-generate the lecture's formulas.")
    p.add_argument("--version", action="version", version=_version())
    sub = p.add_subparsers(dest="command", metavar="{verify,codegen}", parser_class=_Parser)
    v = sub.add_parser(
        "verify", help="check every printed formula against its derivation",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="statuses: verified (the printed formula follows from the derivation), erratum\n"
               "(printed and derived provably differ; the corrected form is shown), missing, failed\n"
               "(the check raised or could not decide).\n"
               "exit status: 0 when every formula is verified or a known erratum (a misprint of the\n"
               "lecture whose corrected form the derivation records, like eq27); 1 when a check\n"
               "failed, a formula is missing, or an erratum is not a known one; 2 for bad usage.")
    v.add_argument("--json", action="store_true", help="print a JSON array instead of a table")
    v.add_argument("--id", action="append", metavar="ID", help="check only this formula (repeatable)")
    g = sub.add_parser("codegen", help="generate the numpy module or the C library")
    g.add_argument("--lang", required=True, choices=("numpy", "c"), help="target language")
    g.add_argument("--out", required=True, metavar="DIR", help="output folder (created if needed)")
    return p


def _version() -> str:
    from symquat import __version__

    return f"symquat {__version__}"


def _verify(args) -> int:
    from symquat.catalog import STATUSES, verify_all
    from symquat.lecture import IDS

    ids = None
    if args.id:
        unknown = [i for i in args.id if i not in IDS]
        if unknown:
            raise UsageError(f"unknown formula ID {unknown[0]!r} (see EQUATIONS.md; e.g. eq9, rules, cayley-klein)")
        ids = list(dict.fromkeys(args.id))  # each ID once, in the order given
    start = time.perf_counter()
    results = verify_all(ids)
    total = time.perf_counter() - start
    counts = {s: sum(r.status == s for r in results) for s in STATUSES}
    if args.json:
        json.dump([r.as_dict() for r in results], sys.stdout, ensure_ascii=False, indent=1)
        sys.stdout.write("\n")
    else:
        width = max(len(r.id) for r in results)
        print(f"{'ID':<{width}}  {'status':<8}  {'seconds':>7}  title")
        for r in results:
            print(f"{r.id:<{width}}  {r.status:<8}  {r.seconds:7.3f}  {r.title}")
        for r in results:
            if r.status in ("erratum", "failed", "missing"):
                print(f"\n{r.id} {r.status}: {r.detail}")
                if r.status == "erratum":
                    if not r.known:
                        print("  not a known misprint of the lecture: a derivation disagrees with it")
                    print(f"  printed:   {r.printed}\n  derived:   {r.derived}\n  corrected: {r.corrected}")
        unknown = sum(r.status == "erratum" and not r.known for r in results)
        summary = ", ".join(f"{counts[s]} {s}" + (f" ({unknown} not a known misprint)" if s == "erratum" and unknown else "")
                            for s in STATUSES)
        print(f"\n{len(results)} formula{'' if len(results) == 1 else 's'}: {summary} ({total:.2f} s)")
    # a known erratum is a finding of the tool (the lecture's misprint), any other is a regression
    unexpected = any(r.status == "erratum" and not r.known for r in results)
    return 0 if counts["missing"] == 0 and counts["failed"] == 0 and not unexpected else 1


def _codegen(args) -> int:
    try:
        from symquat.codegen import write
    except ModuleNotFoundError as exc:
        if exc.name and exc.name.startswith("symquat.codegen"):
            raise UsageError("code generation is not available in this build") from None
        raise
    for path in write(args.lang, args.out):
        print(path)
    return 0


def main(argv=None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.error("a command is required: verify or codegen")
    try:
        if args.command == "verify":
            return _verify(args)
        return _codegen(args)
    except UsageError as exc:
        print(f"symquat: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `symquat verify | head`: the reader left; stop quietly, as cat does
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no error at exit
        except (OSError, ValueError):
            pass
        return 141  # 128 + SIGPIPE, what a shell reports for a program killed by the signal
    except OSError as exc:  # e.g. an --out folder that cannot be written
        print(f"symquat: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
