"""The study command line: ``list``, ``run NAME [...]`` and ``all [...]``.

A run loads the study's default YAML, overlays ``--params FILE`` if given,
validates, computes in a scratch folder and moves the files into ``--out``
only when the study finished, summary.json last. Bad input prints one line
and exits 2 without writing anything. Tests and scripts call
``main(["run", NAME, ...])``.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed

from plants.common.parallel import single_blas_thread
from studies.framework import Study, study_class, study_names
from studies.report import StudyResult, index_html, index_markdown, write_atomic, write_result

RESULTS_DIR = Path("results")
EXIT_BAD_INPUT = 2


class StudyInputError(Exception):
    """Bad command-line arguments or parameter files; the message is one line."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise StudyInputError(f"{self.prog}: {message}")


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seed must be an integer >= 0, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"--seed must be an integer >= 0, got {value}")
    return value


def _add_common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--quick", action="store_true",
                        help="shrink sizes but keep every code path")
    parser.add_argument("--seed", type=_non_negative_int, default=0, help="random seed (>= 0)")


def run_parser(name: str) -> argparse.ArgumentParser:
    parser = _Parser(prog=f"python -m studies run {name}", description=f"Run study {name}.")
    _add_common(parser)
    parser.add_argument("--out", type=Path, default=None,
                        help=f"output folder (default results/{name})")
    parser.add_argument("--params", type=Path, default=None,
                        help="YAML file overriding the study's default parameters")
    return parser


def load_params(study: type[Study], params_file: Path | None):
    """The study's parameters: defaults from its YAML, overlaid by ``params_file``."""
    defaults = study.default_params()
    if params_file is None:
        return defaults
    if not params_file.is_file():
        raise StudyInputError(f"--params {params_file}: no such file")
    try:
        return yaml_load_typed(schema=study.Params, filename=str(params_file), defaults=defaults)
    except (RuntimeError, ValueError, TypeError) as err:
        message = " ".join(str(err).split())
        raise StudyInputError(f"--params {params_file}: {message}") from err


def execute(study: type[Study], params, *, quick: bool, seed: int,
            out_dir: Path) -> StudyResult:
    """Runs ``study`` in a scratch folder and publishes its files into ``out_dir``."""
    out_dir = Path(out_dir)
    out_dir.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(dir=out_dir.parent, prefix=f".{out_dir.name}-"))
    try:
        result = study.compute(params, quick=quick, seed=seed, out_dir=scratch)
        write_result(result, scratch)
        out_dir.mkdir(exist_ok=True)
        files = sorted(scratch.iterdir(), key=lambda p: p.name == "summary.json")
        for path in files:
            os.replace(path, out_dir / path.name)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return result


def _fail(message: str) -> int:
    print(" ".join(message.split()), file=sys.stderr)
    return EXIT_BAD_INPUT


def run_study(study: type[Study], argv=None) -> int:
    """``run NAME [options]`` for one study; returns the exit code."""
    try:
        args = run_parser(study.NAME).parse_args(argv)
        params = load_params(study, args.params)
        study.validate(params)
        out_dir = args.out if args.out is not None else RESULTS_DIR / study.NAME
        execute(study, params, quick=args.quick, seed=args.seed, out_dir=out_dir)
    except StudyInputError as err:
        return _fail(str(err))
    except ValueError as err:
        if os.environ.get("STUDIES_DEBUG"):
            raise
        return _fail(f"{study.NAME}: bad input: {err}")
    print(f"{study.NAME}: wrote {out_dir}/summary.json and report.md")
    return 0


def run_all(argv=None) -> int:
    """Runs every study into results/<name>/ and writes results/index.md."""
    parser = _Parser(prog="python -m studies all", description="Run every study.")
    _add_common(parser)
    parser.add_argument("--out", type=Path, default=RESULTS_DIR, help="results folder")
    try:
        args = parser.parse_args(argv)
    except StudyInputError as err:
        return _fail(str(err))
    results, folders, failed = [], [], []
    for name in study_names():
        study = study_class(name)
        try:
            params = load_params(study, None)
            study.validate(params)
            results.append(execute(study, params, quick=args.quick, seed=args.seed,
                                   out_dir=args.out / name))
            print(f"{name}: done in {results[-1].elapsed_s / 60:.1f} min", file=sys.stderr)
            folders.append(name)
        except ValueError as err:
            failed.append(name)
            print(f"{name}: failed: {err}", file=sys.stderr)
    args.out.mkdir(parents=True, exist_ok=True)
    replays = {f: sorted(p.name for p in (args.out / f).glob("*.html")) for f in folders}
    text = index_markdown(results, folders, replays)
    write_atomic(args.out / "index.md", text)
    write_atomic(args.out / "index.html", index_html(text, args.out))
    print(f"wrote {args.out}/index.md and index.html ({len(results)} studies)")
    return 1 if failed else 0


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    usage = "usage: python -m studies list | run NAME [options] | all [--quick] [--seed N]"
    if not argv or argv[0] in ("-h", "--help"):
        print(usage)
        return 0 if argv else EXIT_BAD_INPUT
    command, rest = argv[0], argv[1:]
    # One BLAS thread: the studies' matrices are small, and on shared cores a
    # second OpenBLAS thread spins against the worker processes (arm-koopman
    # --quick took 24 s wall instead of 5 s under load). numpy and scipy each
    # bring an OpenBLAS; both are loaded first so that the limit covers them.
    import scipy.linalg  # noqa: F401

    single_blas_thread()
    if command == "list":
        for name in study_names():
            print(f"{name}\t{study_class(name).TITLE}")
        return 0
    if command == "all":
        return run_all(rest)
    if command == "run":
        if not rest or rest[0].startswith("-"):
            return _fail(f"run needs a study name; known: {', '.join(study_names())}")
        try:
            study = study_class(rest[0])
        except KeyError:
            return _fail(f"unknown study {rest[0]!r}; known: {', '.join(study_names())}")
        return run_study(study, rest[1:])
    return _fail(f"unknown command {command!r}; {usage}")
