"""Millions of states past one machine: map `Model.rnea_batch` over partitions with Dask
distributed. The model is sent to the workers by pickling (its URDF text and options); each
worker runs its partition in parallel on its own cores.

    pip install ./crates/urdyn-py "dask[distributed]"
    python examples/python/dask_batch.py --states 1000000 --workers 2        # a LocalCluster
    python examples/python/dask_batch.py --scheduler tcp://HOST:8786         # a real cluster

With a real scheduler (`dask scheduler` on one machine, `dask worker tcp://HOST:8786` on the
others, each with urdyn installed), pass its address with --scheduler: the same code runs.
"""

import argparse
import os

import numpy as np

import urdyn

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def torques(model, seed, count):
    """One partition: `count` seeded random states of `model` → their RNEA torques."""
    rng = np.random.default_rng(seed)
    base = np.stack([model.random_configuration(int(s)) for s in rng.integers(0, 2**31, 64)])
    Q = base[rng.integers(0, 64, count)]
    QD = rng.normal(size=(count, model.nv))
    QDD = rng.normal(size=(count, model.nv))
    return model.rnea_batch(Q, QD, QDD)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--urdf", default=os.path.join(ROOT, "robots", "branched.urdf"))
    ap.add_argument("--states", type=int, default=1_000_000)
    ap.add_argument("--partitions", type=int, default=8)
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    ap.add_argument("--check", action="store_true", help="recompute locally and compare")
    args = ap.parse_args()

    from dask.distributed import Client, LocalCluster

    model = urdyn.Model.from_urdf(args.urdf, floating_base=True)
    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        sizes = [args.states // args.partitions + (k < args.states % args.partitions) for k in range(args.partitions)]
        remote_model = client.scatter(model, broadcast=True)
        futures = [client.submit(torques, remote_model, seed, n, pure=False) for seed, n in enumerate(sizes)]
        parts = client.gather(futures)
        total = sum(p.shape[0] for p in parts)
        print(f"{total} states of '{model.name}' (nv = {model.nv}) in {len(parts)} partitions on {len(client.scheduler_info()['workers'])} workers")
        if args.check:
            for seed, (n, part) in enumerate(zip(sizes, parts)):
                np.testing.assert_array_equal(part, torques(model, seed, n))
            print("the distributed results agree with a local rnea_batch, bit for bit")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


if __name__ == "__main__":
    main()
