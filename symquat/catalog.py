"""The catalog: every formula of the lecture, as printed, against its derivation.

For each ID of ``EQUATIONS.md`` the catalog takes the printed form (:mod:`symquat.lecture`), the
derivation (:mod:`symquat.derivations`) and the decision procedure the derivation names
(:mod:`symquat.checks`), and decides a status:

``verified``  every printed member follows from the derived result;
``erratum``   printed and derived provably differ (both are shown, and the corrected form);
              ``known`` when the derivation records the corrected form of a misprint of the
              lecture (eq27), not when a derivation merely disagrees (a regression, or a
              misprint nobody has examined yet);
``missing``   not transcribed or not derived yet;
``failed``    the check raised, or could not decide.

>>> r = check("eq11")
>>> r.id, r.status
('eq11', 'verified')
"""

from __future__ import annotations

import time
import traceback
from dataclasses import asdict, dataclass, field

from symquat import checks
from symquat.derivations import derive, spec
from symquat.display import latex
from symquat.lecture import IDS, INDEX, Formula, Property, printed_entry

__all__ = ["Result", "check", "verify_all", "STATUSES"]

STATUSES = ("verified", "erratum", "missing", "failed")


@dataclass
class Result:
    """The outcome of checking one formula."""

    id: str
    slide: str
    title: str
    status: str
    printed: str | None = None
    derived: str | None = None
    assumptions: list[str] = field(default_factory=list)
    source: str | None = None
    check: str | None = None
    detail: str = ""
    corrected: str | None = None
    known: bool = False  # an erratum whose corrected form the derivation records
    seconds: float = 0.0

    def as_dict(self) -> dict:
        return asdict(self)

    def show(self) -> None:
        """Display the printed form, the derived result and the verdict in a notebook."""
        from IPython.display import Markdown, display

        lines = [f"**{self.id}** ({self.slide}): **{self.status}** — {self.detail}"]
        if self.printed is not None:
            lines.append(f"printed: $\\displaystyle {self.printed}$")
        if self.derived is not None:
            lines.append(f"derived: $\\displaystyle {self.derived}$")
        if self.corrected is not None:
            lines.append(f"corrected: $\\displaystyle {self.corrected}$")
        if self.assumptions:
            lines.append("assuming " + ", ".join(self.assumptions))
        display(Markdown("\n\n".join(lines)))


def _decide(form, d, strategy: str):
    """(status, detail) for a printed form against derivation ``d``."""
    assumptions = d.assumptions
    if isinstance(form, Property):
        res = checks.flatten(form.residual(d.result))
        if checks.is_zero(res, strategy, assumptions):
            return "verified", f"the printed statement holds for the derived result ({strategy})"
        if checks.probe_nonzero(res, assumptions, key=d.id):
            return "erratum", "the printed statement does not hold for the derived result"
        return "failed", f"could not decide: the residual does not reduce to 0 ({strategy})"
    if form.relation == "!=":
        diff = checks.residual(*form.values)
        # the printed claim is that the members differ: identically equal members refute it
        if checks.is_zero(diff, strategy, assumptions):
            return "erratum", "the two printed sides are identically equal"
        witness = checks.flatten(d.result)
        if not checks.is_zero([a - b for a, b in zip(diff, witness)], strategy, assumptions):
            return "failed", "the derived difference is not the difference of the printed members"
        if checks.probe_nonzero(witness, assumptions, key=d.id):
            return "verified", "the two sides differ: the derived difference is not identically 0"
        return "failed", "could not decide whether the difference vanishes"
    bad = []
    for k, member in enumerate(form.values):
        res = checks.residual(member, d.result)
        if not checks.is_zero(res, strategy, assumptions):
            bad.append((k, res))
    if not bad:
        n = len(form.members)
        what = "the printed member equals" if n == 1 else f"all {n} printed members equal"
        return "verified", f"{what} the derived result ({strategy})"
    for k, res in bad:
        if checks.probe_nonzero(res, assumptions, key=d.id):
            return "erratum", f"printed member {k + 1} of {len(form.members)} differs from the derived result"
    return "failed", f"could not decide: the residual does not reduce to 0 ({strategy})"


def check(id: str) -> Result:
    """Check formula ``id``: its printed form against its derivation."""
    if not isinstance(id, str) or id not in INDEX:
        raise KeyError(f"unknown formula ID {id!r}")
    row = INDEX[id]
    result = Result(id=id, slide=row.slide, title=row.title, status="missing")
    start = time.perf_counter()
    entry = printed_entry(id)
    s = spec(id)
    if entry is not None:
        result.source = f"{entry.path}:{entry.line}"
    if entry is None or s is None:
        result.detail = "not transcribed yet" if entry is None else "not derived yet"
        if entry is None and s is None:
            result.detail = "not transcribed or derived yet"
        result.seconds = time.perf_counter() - start
        return result
    try:
        form = entry.build()
        result.printed = form.latex()
        d = derive(id)
        result.check = s.check
        result.derived = latex(d.result)
        result.assumptions = [a.text for a in d.assumptions]
        result.status, result.detail = _decide(form, d, s.check)
        if result.status == "erratum" and isinstance(form, Formula) and form.relation == "!=":
            result.corrected = form.latex().replace(r" \neq ", " = ")
        elif result.status == "erratum":
            result.known = d.corrected is not None
            fixed = d.corrected if d.corrected is not None else d.result
            lhs = getattr(form, "lhs", None)
            result.corrected = (f"{lhs} = " if lhs else "") + latex(fixed)
    except Exception as exc:  # a broken check is reported, never hidden or counted as verified
        result.status = "failed"
        tb = traceback.extract_tb(exc.__traceback__)[-1]
        result.detail = f"{type(exc).__name__}: {exc} (at {tb.filename.rsplit('/', 1)[-1]}:{tb.lineno})"
    result.seconds = time.perf_counter() - start
    return result


def verify_all(ids=None) -> list[Result]:
    """Check every formula (or those of ``ids``), in lecture order.

    >>> [(r.id, r.status) for r in verify_all(["eq11", "eq12"])]
    [('eq11', 'verified'), ('eq12', 'verified')]
    """
    chosen = IDS if ids is None else tuple(ids)
    return [check(i) for i in chosen]
