"""``python -m manip.cli``: the ``manip`` command."""

from manip.cli import main

raise SystemExit(main())
