"""A stopping signal that arrives while a stage writes to its tracking store takes effect when the write
returns (the store's transaction completes); a second one during the write stops the stage at once."""

from __future__ import annotations

import os
import signal

import pytest
import typer

from pnmp_app.stop_signals import signals_deferred, signals_stop_the_stage


def test_a_signal_during_a_write_stops_the_stage_when_the_write_returns():
    done = []
    with pytest.raises(typer.Exit) as stopped, signals_stop_the_stage():
        with signals_deferred():
            os.kill(os.getpid(), signal.SIGTERM)
            done.append("the write went on")
        done.append("after the write")   # never reached: the stage stops here
    assert done == ["the write went on"] and stopped.value.exit_code == 128 + signal.SIGTERM


def test_a_second_signal_during_the_write_stops_it_at_once():
    done = []
    with pytest.raises(typer.Exit) as stopped, signals_stop_the_stage():
        with signals_deferred():
            os.kill(os.getpid(), signal.SIGINT)
            done.append("first")
            os.kill(os.getpid(), signal.SIGINT)
            done.append("second")   # never reached
    assert done == ["first"] and stopped.value.exit_code == 128 + signal.SIGINT
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler   # the handlers are given back
