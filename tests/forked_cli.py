"""Real stage processes without paying their imports each time: a server process imports the CLI and the
stages once (torch, Lightning and MLflow: 7-11 CPU seconds per process), then forks one child per command.

A child is a real process (its own pid, signals, locks, exit status, stdout and stderr pipes) running
``pnmp <args>`` (or ``python -c <script> <args>``) in the cwd and environment it is given; what it does not
repeat is a fresh interpreter's start, which the DVC test and the plug-in test still run. The server holds
no store, thread or cache when it forks (it only imports), and it is the children's parent: it reaps them
and reports each exit status over its socket. Run as ``python forked_cli.py FD`` by :class:`ForkServer`.
"""

from __future__ import annotations

import json
import os
import selectors
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

PRELOADED = ("pnmp_app.cli", "pnmp_app.sample", "pnmp_app.label", "pnmp_app.queries", "pnmp_app.train",
             "pnmp_app.evaluate", "pnmp_app.stop_signals", "torch.distributed")


# --- the server (its own process) -------------------------------------------------------------------------

def _run_child(request: dict, fds: list[int]) -> None:
    """In the forked child: the request's stdio, cwd, environment and default signal handlers, then the
    command; ends the interpreter (SystemExit) with the command's exit status."""
    for fd, target in zip(fds, (0, 1, 2)):
        os.dup2(fd, target)
        os.close(fd)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    for sig in (signal.SIGTERM, signal.SIGCHLD, signal.SIGHUP):
        signal.signal(sig, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    if request["script"] is not None:
        sys.argv = ["-c", *request["args"]]
        exec(compile(request["script"], "<string>", "exec"), {"__name__": "__main__"})
        raise SystemExit(0)
    from pnmp_app.cli import app

    sys.argv = ["pnmp", *request["args"]]
    app(prog_name="pnmp")
    raise SystemExit(0)


def _serve(conn: socket.socket) -> None:
    """Fork a child per request (JSON with three fds for stdin, stdout, stderr), answer its pid, and report
    every child's exit status as it ends; return when the client closes the socket."""
    while True:
        reaped = True
        while reaped:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                break
            reaped = pid != 0
            if reaped:
                conn.sendall(json.dumps({"exit": pid, "code": os.waitstatus_to_exitcode(status)}).encode() + b"\n")
        if not _readable(conn, 0.02):
            continue
        message, fds, _, _ = socket.recv_fds(conn, 1 << 20, 3)
        if not message:
            return
        pid = os.fork()
        if pid == 0:
            conn.close()
            _run_child(json.loads(message), fds)
        for fd in fds:
            os.close(fd)
        conn.sendall(json.dumps({"pid": pid}).encode() + b"\n")


def _readable(conn: socket.socket, timeout: float) -> bool:
    with selectors.DefaultSelector() as selector:
        selector.register(conn, selectors.EVENT_READ)
        return bool(selector.select(timeout))


# --- the client (in the test process) ----------------------------------------------------------------------

class ForkServer:
    """The server process of this test worker, started at the first command."""

    def __init__(self):
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)   # one message a packet
        self._proc = subprocess.Popen([sys.executable, __file__, str(theirs.fileno())], pass_fds=[theirs.fileno()],
                                      stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                      env={**os.environ, "OMP_NUM_THREADS": "1"})
        theirs.close()
        self._conn, self._buffer, self._exits = ours, b"", {}
        self._lock = threading.Lock()

    def start(self, args: list[str], cwd: Path | str | None = None, env: dict | None = None,
              script: str | None = None, stdout: int = subprocess.PIPE,
              stderr: int = subprocess.PIPE) -> "ForkedProcess":
        """``pnmp args`` (or ``python -c script args``) in a forked child, as ``subprocess.Popen`` would run
        it with ``stdout``/``stderr`` each ``subprocess.PIPE`` or ``subprocess.DEVNULL`` (text pipes)."""
        ends, ours = [os.open(os.devnull, os.O_RDONLY)], []
        for kind in (stdout, stderr):
            if kind == subprocess.PIPE:
                read, write = os.pipe()
                ends.append(write)
                ours.append(open(read, encoding="utf-8", errors="replace"))
            else:
                ends.append(os.open(os.devnull, os.O_WRONLY))
                ours.append(None)
        request = {"args": [str(a) for a in args], "cwd": str(cwd or os.getcwd()), "env": dict(env or os.environ),
                   "script": script}
        with self._lock:
            socket.send_fds(self._conn, [json.dumps(request).encode()], ends)
            for fd in ends:
                os.close(fd)
            while (message := self._message(None)) is None or "pid" not in message:
                pass
        return ForkedProcess(self, message["pid"], *ours)

    def _message(self, timeout: float | None) -> dict | None:
        """The server's next message (an exit is recorded), None when none comes within ``timeout`` s."""
        while b"\n" not in self._buffer:
            if timeout is not None and not _readable(self._conn, timeout):
                return None
            chunk = self._conn.recv(1 << 16)
            if not chunk:
                raise RuntimeError(f"the fork server ended (exit {self._proc.wait()})")
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        message = json.loads(line)
        if "exit" in message:
            self._exits[message["exit"]] = message["code"]
        return message

    def exit_code(self, pid: int, timeout: float | None) -> int | None:
        """``pid``'s exit status once the server has reaped it (None while it runs after ``timeout`` s)."""
        deadline = None if timeout is None else time.monotonic() + timeout
        with self._lock:
            while pid not in self._exits:
                left = 0.05 if deadline is None else min(deadline - time.monotonic(), 0.05)
                if self._message(max(left, 0.0)) is None and deadline is not None and time.monotonic() >= deadline:
                    return None
            return self._exits[pid]

    def close(self) -> None:
        self._conn.close()
        self._proc.wait(timeout=30)


class ForkedProcess:
    """The part of ``subprocess.Popen`` that the fault tests use, for a child of :class:`ForkServer`."""

    def __init__(self, server: ForkServer, pid: int, stdout, stderr):
        self._server, self.pid, self.stdout, self.stderr = server, pid, stdout, stderr
        self.returncode: int | None = None

    def poll(self) -> int | None:
        if self.returncode is None:
            self.returncode = self._server.exit_code(self.pid, 0)
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        if self.returncode is None:
            self.returncode = self._server.exit_code(self.pid, timeout)
            if self.returncode is None:
                raise subprocess.TimeoutExpired(f"pid {self.pid}", timeout)
        return self.returncode

    def communicate(self, timeout: float | None = None) -> tuple[str | None, str | None]:
        """Read stdout and stderr to their ends (each in a thread, as Popen does), then wait."""
        texts: dict[int, str] = {}
        readers = [threading.Thread(target=lambda i=i, f=f: texts.__setitem__(i, f.read()), daemon=True)
                   for i, f in enumerate((self.stdout, self.stderr)) if f is not None]
        for reader in readers:
            reader.start()
        deadline = None if timeout is None else time.monotonic() + timeout
        for reader in readers:
            reader.join(None if deadline is None else max(deadline - time.monotonic(), 0))
            if reader.is_alive():
                raise subprocess.TimeoutExpired(f"pid {self.pid}", timeout)
        self.wait(None if deadline is None else max(deadline - time.monotonic(), 0.1))
        return tuple(texts.get(i) for i in range(2))

    def send_signal(self, sig: int) -> None:
        if self.poll() is None:
            os.kill(self.pid, sig)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)


if __name__ == "__main__":
    import importlib

    for name in PRELOADED:
        importlib.import_module(name)
    assert threading.active_count() == 1, f"a thread at fork time: {threading.enumerate()}"
    import gc

    gc.freeze()   # the imports' objects: no child's collections walk them, and its exit takes 0.5 s, not 2 s
    _serve(socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET, fileno=int(sys.argv[1])))
