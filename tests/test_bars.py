"""Progress in a log that is not a terminal: plain lines, not rich's bar (which draws nothing there)."""

from __future__ import annotations

from pnmp import bars


def test_a_log_gets_a_line_per_tenth_and_one_at_the_end(capsys):
    done = list(bars.track(range(25), "sampling demo2d"))
    assert done == list(range(25))
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("sampling demo2d: 3/25 (") and lines[-1].startswith("sampling demo2d: 25/25 (")
    assert len(lines) == 9   # 3, 6, 9, ..., 24 (each 2.5 more than the last line's), then 25


def test_a_bar_says_its_new_description_and_nothing_when_disabled(capsys):
    with bars.Bar("feasible queries", 4) as bar:
        bar.update(completed=4, description="feasible queries (1 dropped)")
    with bars.Bar("off", 4, disable=True) as bar:
        bar.advance(4)
    [line] = capsys.readouterr().out.splitlines()
    assert line.startswith("feasible queries (1 dropped): 4/4 (")


def test_a_batch_none_of_whose_queries_ends_still_says_where_it_is(capsys, monkeypatch):
    """Every LINE_SECONDS a line with the new description, though the count has not moved; none where
    neither has."""
    monkeypatch.setattr(bars, "LINE_SECONDS", 0.0)
    with bars.Bar("planning", 100) as bar:
        for it in (1, 2, 2):
            bar.update(completed=0, description=f"planning (iteration {it} of at most 9)")
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in lines] == ["planning (iteration 1 of at most 9)",
                                                      "planning (iteration 2 of at most 9)"]
