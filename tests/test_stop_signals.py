"""A stopping signal that arrives while a stage writes to its tracking store takes effect when the write
returns (the store's transaction completes); a second one during the write stops the stage at once."""

from __future__ import annotations

import os
import signal

import pytest
import typer

from pnmp_app.stop_signals import signals_deferred, signals_stop_the_stage


def _signalled_write(sig: int, times: int) -> tuple[list[str], int]:
    """Send ``sig`` ``times`` times inside a tracking write of a stage: the steps that ran, the exit code."""
    done = []
    with pytest.raises(typer.Exit) as stopped, signals_stop_the_stage():
        with signals_deferred():
            for k in range(times):
                os.kill(os.getpid(), sig)
                done.append(f"after signal {k + 1}")
        done.append("after the write")   # never reached: the stage stops before
    return done, stopped.value.exit_code


def test_a_signal_during_a_write_stops_the_stage_when_the_write_returns():
    assert _signalled_write(signal.SIGTERM, 1) == (["after signal 1"], 128 + signal.SIGTERM)


def test_a_second_signal_during_the_write_stops_it_at_once():
    inherited = signal.getsignal(signal.SIGINT)   # ignored where the suite was started in the background
    assert _signalled_write(signal.SIGINT, 2) == (["after signal 1"], 128 + signal.SIGINT)
    assert signal.getsignal(signal.SIGINT) is inherited   # the handlers are given back
