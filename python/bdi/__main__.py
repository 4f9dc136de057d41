"""``python -m bdi``: the ``bdi`` command line."""

from .cli import main

raise SystemExit(main())
