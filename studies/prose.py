"""Report prose from Jinja templates: the words live in templates, the numbers come in as values.

Each study's "where we differ" section is a template
(``studies/<package>/differences.md.j2``) rendered with the run's metric
values, so a sentence is chosen by a condition on the number beside it and
cannot contradict it. Templates may wrap long sentences over several lines:
``render`` rejoins them (see ``reflow``), so a template reads like prose and
the report gets one line per paragraph, bullet or table row.
"""

import math
from pathlib import Path

import jinja2

__all__ = ["finite", "number", "reflow", "render"]

_ROOT = Path(__file__).parent


def finite(value) -> bool:
    """True for a real, finite number (bools, None and NaN are not)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _fmt(value, spec: str) -> str:
    """``{{ x | fmt(".3g") }}``: Python's format mini-language."""
    if isinstance(value, jinja2.Undefined):
        value._fail_with_undefined_error()  # names the missing value
    return format(value, spec)


_ENV = jinja2.Environment(
    loader=jinja2.FileSystemLoader(_ROOT), undefined=jinja2.StrictUndefined,
    trim_blocks=True, lstrip_blocks=True, autoescape=False, keep_trailing_newline=False)
_ENV.filters["fmt"] = _fmt
_ENV.tests["finite"] = finite
_ENV.globals.update(finite=finite, math=math, max=max, min=min, abs=abs, round=round,
                    len=len, sorted=sorted, zip=zip)

# A template line starting with one of these begins a new output line; any other
# non-blank line continues the one before it.
_STARTS = ("- ", "* ", "|", "#", "> ")


def reflow(text: str) -> str:
    """Joins wrapped template lines: blank lines separate paragraphs, a line that
    starts a bullet, table row, heading or quote starts a new line, and every
    other line continues the previous one (one space between). Blank paragraphs
    left by conditions that chose no sentence disappear."""
    lines: list[str] = []
    for raw in text.splitlines():
        line = raw.strip()
        if not line:
            if lines and lines[-1]:
                lines.append("")
        elif lines and lines[-1] and not line.startswith(_STARTS) \
                and not lines[-1].startswith("|"):
            lines[-1] = f"{lines[-1]} {line}"
        else:
            lines.append(line)
    return "\n".join(lines).strip()


def number(values: dict, key: str) -> float:
    """``values[key]`` as a float; NaN when the key is missing or its value is None."""
    value = values.get(key)
    return float("nan") if value is None else float(value)


def render(template: str, **context) -> str:
    """Renders ``template`` (a path under ``studies/``) with ``context`` and reflows it.

    With a ``values`` dict (metric key -> value) in the context, the template
    also gets ``value(key)``: that metric as a float, NaN when it is missing
    or None, so that a comparison on a metric the run did not produce is false.
    An undefined name raises ``jinja2.UndefinedError``: a template never prints
    an empty hole where a value was meant to be.
    """
    if "values" in context:
        context.setdefault("value", lambda key: number(context["values"], key))
    return reflow(_ENV.get_template(template).render(**context))
