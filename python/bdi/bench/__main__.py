"""``python -m bdi.bench``: the whole benchmark suite (bdi.bench.suite)."""

from .suite import main

if __name__ == "__main__":
    main()
