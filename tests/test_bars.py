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
