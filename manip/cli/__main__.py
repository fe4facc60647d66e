"""``python -m manip.cli``: the ``manip`` command."""

from . import main

raise SystemExit(main())
