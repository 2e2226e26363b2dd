import json

import numpy as np

from studies.report import (
    Figure,
    Metric,
    StudyResult,
    attach_paper_values,
    format_value,
    index_markdown,
    metrics_table,
    summary_dict,
    write_atomic,
    write_result,
)


def result():
    return StudyResult(
        study="demo", title="Demo", quick=True, seed=1, params={"a": np.float64(1.5)},
        metrics={
            "x": Metric(np.float64(2.0), "kPa", "the x", "a|b"),
            "flag": Metric(np.bool_(True)),
            "bad": Metric(float("nan")),
            "arr": Metric(np.array([1, 2])),
        },
        figures=[Figure("f.png", "a figure")],
    )


def test_summary_is_plain_json():
    doc = summary_dict(result())
    text = json.dumps(doc)
    assert json.loads(text)["metrics"]["x"] == {"value": 2.0, "paper": None, "unit": "kPa",
                                                "note": "a|b"}
    assert doc["metrics"]["flag"]["value"] is True
    assert doc["metrics"]["bad"]["value"] is None
    assert doc["metrics"]["arr"]["value"] == [1, 2]
    assert doc["params"] == {"a": 1.5}


def test_table_escapes_pipes_and_formats():
    table = metrics_table(result())
    assert "a\\|b" in table
    assert format_value(True) == "yes" and format_value(None) == "—"
    assert format_value(0.123456789) == "0.1235"


def test_attach_paper_values():
    metrics = {"capstan_mu_mean": Metric(0.2), "other": Metric(1.0)}
    attach_paper_values("vine-environment", metrics)
    assert metrics["capstan_mu_mean"].paper == 0.234
    assert metrics["capstan_mu_mean"].source == "Sec. 2.4.1"
    assert metrics["other"].paper is None


def test_write_atomic_replaces_and_leaves_no_temp(tmp_path):
    target = tmp_path / "s.json"
    write_atomic(target, "one")
    write_atomic(target, "two")
    assert target.read_text() == "two"
    assert [p.name for p in tmp_path.iterdir()] == ["s.json"]


def test_write_result_and_index(tmp_path):
    write_result(result(), tmp_path)
    assert json.loads((tmp_path / "summary.json").read_text())["study"] == "demo"
    assert "![a figure](f.png)" in (tmp_path / "report.md").read_text()
    index = index_markdown([result()], ["demo"])
    assert "![a figure](demo/f.png)" in index and "| the x (`x`)" in index


def test_row_status_judges_each_row():
    from studies.report import row_status

    assert row_status(Metric(1.05, paper=1.0)) == "reproduced"
    assert row_status(Metric(1.3, paper=1.0)).startswith("differs")
    assert row_status(Metric(8.0, paper=30.0, bound="upper")) == "reproduced"
    assert row_status(Metric(40.0, paper=30.0, bound="upper")).startswith("differs")
    assert row_status(Metric(True, paper=True)) == "reproduced"
    assert row_status(Metric([1.0, 2.0], paper=[1.0, 2.5])).startswith("differs")
    assert row_status(Metric(1.0)) == "no number in the text"
    assert row_status(Metric(1.0, paper=2.0, not_reproducible="no diameter")).startswith(
        "not reproducible")


def test_index_html_embeds_figures(tmp_path):
    from studies.report import index_html

    (tmp_path / "demo").mkdir()
    (tmp_path / "demo" / "f.png").write_bytes(b"\x89PNG fake")
    text = index_markdown([result()], ["demo"], {"demo": ["replay.html"]})
    assert "[replay.html](demo/replay.html)" in text
    page = index_html(text, tmp_path)
    assert "data:image/png;base64," in page and "<table>" in page
