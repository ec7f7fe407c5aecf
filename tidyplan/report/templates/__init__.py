"""The Jinja2 templates of the reports (package data) and the environment that loads them."""

from __future__ import annotations

from functools import lru_cache


@lru_cache(maxsize=1)
def environment():
    """A Jinja2 Environment over this package's *.j2 files, autoescaping HTML."""
    import jinja2

    env = jinja2.Environment(loader=jinja2.PackageLoader("tidyplan.report", "templates"),
                             autoescape=jinja2.select_autoescape(["html", "j2"]), undefined=jinja2.StrictUndefined,
                             trim_blocks=True, lstrip_blocks=True)
    env.filters["secs"] = lambda v: "–" if v is None else f"{float(v):.2f} s"
    env.filters["pct"] = lambda v: "–" if v is None else f"{100 * float(v):.0f}%"
    return env
