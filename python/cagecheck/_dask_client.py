"""The Dask client both cluster runners use (`python3 -m cagecheck.dask batch|crosscheck|region`):
a scheduler given by address, or a local cluster of one-thread worker processes."""


class SchedulerUnreachable(Exception):
    """The scheduler did not answer within the connect timeout (the runners exit 2)."""


def open_client(scheduler, connect_timeout, workers):
    """(client, cluster): connected to `scheduler` (cluster None), or to a new local cluster of
    `workers` processes with one thread each. Raises SchedulerUnreachable."""
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout=connect_timeout), None
        except (OSError, TimeoutError) as e:
            raise SchedulerUnreachable(f"cannot reach the scheduler at {scheduler} within "
                                       f"{connect_timeout:g} s: {e}") from e
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def close_client(client, cluster):
    """Closes what open_client opened."""
    client.close()
    if cluster is not None:
        cluster.close()
