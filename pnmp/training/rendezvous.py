"""The start of a distributed training under Lightning's ``ddp`` strategies (:class:`RendezvousDDP`): rank 0's
rendezvous store listens on the main address only (``MASTER_ADDR``, 127.0.0.1 unless set; torch's own
store listens on every interface), and every rank waits for the others in Python, where a stopping signal
ends the wait, for at most ``train.start_timeout_s``, then a one-line error saying how many joined.
"""

from __future__ import annotations

import socket
import time
from datetime import timedelta

import torch.distributed as dist
from lightning.fabric.plugins.environments import ClusterEnvironment, TorchElasticEnvironment
from lightning.fabric.utilities.distributed import _init_dist_connection
from lightning.fabric.utilities.seed import reset_seed
from lightning.pytorch.strategies import DDPStrategy
from typing_extensions import override

from pnmp.errors import PnmpError

JOINED_KEY = "pnmp/joined"   # the store's count of the ranks that have connected
POLL_S = 0.05                # how often a rank reads that count while it waits


def listening_socket(host: str, port: int) -> socket.socket:
    """A TCP socket listening on ``host``'s first address only, or a one-line error."""
    try:
        family, kind, proto, _, address = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0]
        sock = socket.socket(family, kind, proto)
    except OSError as exc:
        raise PnmpError(f"MASTER_ADDR: {host!r}: not an address ({exc.strerror or exc})") from None
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind(address)
        sock.listen(socket.SOMAXCONN)
    except OSError as exc:
        sock.close()
        raise PnmpError(f"MASTER_ADDR, MASTER_PORT: {host}:{port}: rank 0 cannot listen there "
                        f"({exc.strerror or exc})") from None
    return sock


def answers(host: str, port: int, deadline: float) -> bool:
    """Whether ``host`` accepts a connection on ``port`` before ``deadline`` (``time.monotonic``), tried in
    Python (torch's own connect waits in C, deaf to signals, and logs each retry)."""
    while time.monotonic() < deadline:
        try:
            socket.create_connection((host, port), timeout=1).close()
            return True
        except OSError:
            time.sleep(POLL_S)
    return False


class RendezvousDDP(DDPStrategy):
    """Lightning's DDP whose processes meet through a store of its own (see the module's docstring); under
    torchrun, whose agent holds the store, Lightning's own start."""

    def __init__(self, start_timeout_s: float, **kwargs):
        super().__init__(**kwargs)
        self.start_timeout_s = start_timeout_s

    @override
    def setup_distributed(self) -> None:
        if isinstance(self.cluster_environment, TorchElasticEnvironment):
            super().setup_distributed()
            return
        reset_seed()
        self.set_world_ranks()
        self._process_group_backend = self._get_process_group_backend()
        store = self._joined_store()
        device = self.root_device if self.root_device.type != "cpu" else None
        _init_dist_connection(self.cluster_environment, self._process_group_backend, timeout=self._timeout,
                              device_id=device, store=store)

    def _joined_store(self) -> dist.TCPStore:
        """The rendezvous store once every rank has connected to it (rank 0 serves it)."""
        env: ClusterEnvironment = self.cluster_environment
        host, port, world = env.main_address, env.main_port, self.world_size
        deadline = time.monotonic() + self.start_timeout_s
        timeout = timedelta(seconds=self.start_timeout_s)
        if self.global_rank == 0:
            sock = listening_socket(host, port)
            store = dist.TCPStore(host, port, world, True, timeout, wait_for_workers=False,
                                  master_listen_fd=sock.detach())   # the store owns the socket from here
        elif answers(host, port, deadline):
            store = dist.TCPStore(host, port, world, False, timeout, wait_for_workers=False)
        else:
            raise self._not_joined(f"rank {self.global_rank} found no rank 0 at {host}:{port}",
                                   "start rank 0 too (NODE_RANK=0, on the machine at MASTER_ADDR)")
        joined = store.add(JOINED_KEY, 1)
        while joined < world:
            if time.monotonic() > deadline:
                raise self._not_joined(f"{joined} of the {world} processes{self._layout()} joined", self._missing())
            time.sleep(POLL_S)
            joined = store.add(JOINED_KEY, 0)
        store.set_timeout(self._timeout)   # from here on, the process group's timeout
        return store

    def _layout(self) -> str:
        return f" ({self.num_nodes} nodes x {self.num_processes})" if self.num_nodes > 1 else ""

    def _missing(self) -> str:
        """What the processes that did not join may be doing, and what to do about it."""
        if self.num_nodes > 1:
            return ("the other nodes never joined: start the same command on every node, with MASTER_ADDR set "
                    "to rank 0's address")
        return "the others did not start (see their errors)"

    def _not_joined(self, what: str, why: str) -> PnmpError:
        """The one-line error of a start whose processes did not all join in time."""
        several_nodes = self.num_nodes > 1
        key, value = ("train.num_nodes", self.num_nodes) if several_nodes else ("train.devices", self.num_processes)
        return PnmpError(f"{key}: {value}: {what} within train.start_timeout_s = {self.start_timeout_s:g} s; "
                         f"{why}; or raise train.start_timeout_s")
