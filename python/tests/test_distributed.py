"""hatp.sweep_distributed on a Dask LocalCluster of two worker processes: the box sweep run in
shards, each worker loading the domain itself, merges into exactly Domain.sweep's result."""

import pytest

import hatp
from conftest import EXAMPLES

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    with distributed.Client(cluster) as dask_client:
        yield dask_client
    cluster.close()


def shards_supported(domain: hatp.Domain, sweep: str) -> bool:
    return len(domain.sweep(sweep, shard=(0, 2))) < len(domain.sweep(sweep))


def register_distance(domain):
    domain.register_function("distance", lambda a, b: 0)


def test_one_shard_on_a_worker_is_the_whole_sweep(client, box):
    merged = hatp.sweep_distributed(EXAMPLES / "box.hatp", "paper", client, shards=1)
    assert merged == box.sweep("paper")


@pytest.mark.parametrize("sweep", ["paper", "full"])
def test_box_sweep_in_shards_merges_into_the_single_process_result(client, box, sweep):
    if not shards_supported(box, sweep):
        pytest.skip("this build of the library does not split sweeps into shards yet (SweepOptions::shard_index)")
    whole = box.sweep(sweep)
    merged = hatp.sweep_distributed(EXAMPLES / "box.hatp", sweep, client)  # one shard per worker: 2
    assert merged == whole
    assert merged.to_tsv() == whole.to_tsv()
    assert hatp.sweep_distributed(EXAMPLES / "box.hatp", sweep, client, shards=5, beliefs="observed") == \
        box.sweep(sweep, beliefs="observed")


def test_workers_report_broken_domains(client, tmp_path):
    broken = tmp_path / "broken.hatp"
    broken.write_text("domain broken;\nplace a\n")
    with pytest.raises(hatp.CheckError):
        hatp.sweep_distributed(broken, "paper", client, shards=1)
    with pytest.raises(ValueError):
        hatp.sweep_distributed(EXAMPLES / "box.hatp", "paper", client, shards=0)
