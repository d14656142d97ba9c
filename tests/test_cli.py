"""``symquat verify``: the table, --json, --id, exit statuses, one-line errors."""

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest

from symquat import catalog, cli
from symquat.catalog import Result

ROOT = Path(__file__).resolve().parent.parent


def _run(capsys, *argv):
    try:
        code = cli.main(list(argv))
    except SystemExit as exc:  # argparse's own errors exit directly
        code = exc.code
    out, err = capsys.readouterr()
    return code, out, err


def test_table_has_a_row_per_id_and_a_summary(capsys):
    code, out, err = _run(capsys, "verify", "--id", "eq9", "--id", "rules")
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0].split() == ["ID", "status", "seconds", "title"]
    assert lines[1].split()[:2] == ["eq9", "verified"]
    assert lines[2].split()[:2] == ["rules", "verified"]
    assert lines[-1].startswith("2 formulas: 2 verified, 0 erratum, 0 missing, 0 failed")


def test_json_fields_and_source_line(capsys):
    code, out, _ = _run(capsys, "verify", "--json", "--id", "eq13")
    assert code == 0
    (entry,) = json.loads(out)
    for key in ("id", "title", "status", "printed", "derived", "assumptions", "source", "seconds"):
        assert key in entry
    assert entry["id"] == "eq13" and entry["status"] == "verified"
    assert entry["assumptions"] == ["|Λ| ≠ 0"]
    assert r"\frac{\bar{\Lambda}}{|\Lambda|}" in entry["printed"]
    path, line = entry["source"].rsplit(":", 1)
    assert (ROOT / path).read_text(encoding="utf-8").splitlines()[int(line) - 1] == '@printed("eq13")'


@pytest.mark.parametrize("argv, words", [
    (["verify", "--id", "eq99"], "unknown formula ID 'eq99'"),
    (["verify", "--frobnicate"], "unrecognized arguments"),
    (["frobnicate"], "invalid choice"),
    ([], "a command is required"),
])
def test_misuse_is_one_line_and_exit_2(capsys, argv, words):
    code, out, err = _run(capsys, *argv)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and words in err and "Traceback" not in err


def _fake(statuses):
    # "erratum" is a known misprint (its derivation records the corrected form), "erratum?" not
    return lambda ids=None: [Result(id=f"x{k}", slide="s", title="t", status=s.rstrip("?"),
                                    known=not s.endswith("?")) for k, s in enumerate(statuses)]


@pytest.mark.parametrize("statuses, code", [
    (["verified", "verified"], 0),
    (["verified", "erratum"], 0),
    (["verified", "erratum?"], 1),
    (["verified", "missing"], 1),
    (["failed", "verified"], 1),
])
def test_exit_status(capsys, monkeypatch, statuses, code):
    monkeypatch.setattr(catalog, "verify_all", _fake(statuses))
    assert _run(capsys, "verify")[0] == code


def test_a_derivation_that_regresses_to_an_erratum_fails_the_command(capsys, monkeypatch):
    """eq27 is a known misprint (exit 0); eq9 turning into an erratum is a regression (exit 1)."""
    code, out, _ = _run(capsys, "verify", "--id", "eq27")
    assert code == 0 and "1 erratum, " in out and "not a known misprint" not in out
    real = catalog.derive

    def broken(id):
        d = real(id)
        if id != "eq9":
            return d
        # a copy (derive caches its derivations), with a wrong last step: the result
        wrong = dataclasses.replace(d, steps=list(d.steps), assumptions=list(d.assumptions))
        wrong.step("a wrong last step", 2 * d.result)
        return wrong

    monkeypatch.setattr(catalog, "derive", broken)
    code, out, _ = _run(capsys, "verify", "--id", "eq9", "--id", "eq27")
    assert code == 1
    assert "eq9 erratum" in out and "not a known misprint of the lecture" in out
    assert out.splitlines()[-1].startswith("2 formulas: 0 verified, 2 erratum (1 not a known misprint), 0 missing")
    code, out, _ = _run(capsys, "verify", "--json", "--id", "eq9", "--id", "eq27")
    assert [(e["id"], e["status"], e["known"]) for e in json.loads(out)] == [
        ("eq9", "erratum", False), ("eq27", "erratum", True)]


def test_verify_help_states_the_statuses_and_exit_codes(capsys):
    code, out, _ = _run(capsys, "verify", "--help")
    assert code == 0 and "exit status: 0 when every formula is verified or a known erratum" in out


def test_the_command_runs_as_a_module_without_a_traceback():
    proc = subprocess.run([sys.executable, "-m", "symquat.cli", "verify", "--id", "nope"],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == ["symquat: error: unknown formula ID 'nope' (see EQUATIONS.md; e.g. eq9, rules, cayley-klein)"]


def test_issue_python_dash_m_symquat():
    """`python -m symquat` used to fail: the package had no __main__."""
    proc = subprocess.run([sys.executable, "-m", "symquat", "verify", "--id", "eq11"],
                          capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines()[1].split()[:2] == ["eq11", "verified"]
    proc = subprocess.run([sys.executable, "-m", "symquat"], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1


def test_issue_repeated_id_is_checked_once(capsys):
    """`--id eq9 --id eq9` used to check and list eq9 twice."""
    code, out, err = _run(capsys, "verify", "--json", "--id", "eq9", "--id", "rules", "--id", "eq9")
    assert code == 0
    assert [r["id"] for r in json.loads(out)] == ["eq9", "rules"]


def test_issue_broken_pipe_is_quiet():
    """`symquat verify --json | head -c 5` used to print "symquat: error: [Errno 32] Broken pipe"
    and exit 2, as for a real error."""
    proc = subprocess.Popen([sys.executable, "-m", "symquat", "verify", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    proc.stdout.read(5)
    proc.stdout.close()  # the reader leaves early
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) in (0, 141)  # 0 if everything fitted in the pipe's buffer
    assert err == ""
