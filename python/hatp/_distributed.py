"""Sweeps split into shards over a Dask cluster (hatp.sweep_distributed).

A shard is the library's form of ``hatp sweep --shard K/N``: the problems whose number is K
modulo N. Each worker loads the domain from its path itself (a Domain is not sent over the
wire), runs one shard, and sends back its SweepResult; the shards' rows merged by number are
exactly the single-process result.
"""

from __future__ import annotations

from typing import Callable, Optional

from . import _hatp


def sweep_shard(domain_path: str, sweep: str, shard_index: int, shard_count: int,
                prepare: Optional[Callable] = None, **options) -> "_hatp.SweepResult":
    """Loads the domain at ``domain_path`` and runs shard ``shard_index`` of ``shard_count`` of
    ``sweep`` (``options`` as for Domain.sweep). ``prepare(domain)``, when given, runs first
    (to register host functions)."""
    from . import load  # the package's load: raises CheckError on a broken file

    domain = load(domain_path)
    if prepare is not None:
        prepare(domain)
    return domain.sweep(sweep, shard=(shard_index, shard_count), **options)


def sweep_distributed(domain_path: str, sweep: str, client, shards: Optional[int] = None,
                      prepare: Optional[Callable] = None, **options) -> "_hatp.SweepResult":
    """Runs ``sweep`` of the domain at ``domain_path`` on a Dask ``distributed.Client``, in
    ``shards`` shards (default: one per worker), and merges them into one SweepResult equal to
    ``Domain.sweep(sweep, **options)``. ``domain_path`` must be readable by every worker;
    ``prepare(domain)`` runs on each worker after loading (register host functions there); it
    must be picklable. ``options``: as for Domain.sweep (``jobs`` is per worker; default 1)."""
    if shards is None:
        shards = max(1, len(client.scheduler_info().get("workers", {})))
    if shards < 1:
        raise ValueError("shards must be ≥ 1")
    options.setdefault("jobs", 1)
    futures = [client.submit(sweep_shard, str(domain_path), sweep, k, shards, prepare, pure=False, **options)
               for k in range(shards)]
    return _hatp._merge_sweep_shards(client.gather(futures))
