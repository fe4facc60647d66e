"""Hostile-input corpus: robot files, arguments and outputs that try to break ``manip``.

Robot files are untrusted input. Every case in :mod:`hostile.cases` runs the real command line in
its own process (:mod:`hostile.run_case`) and must be answered with one line on stderr and exit
status 2 (bad input), 1 (a valid question with a negative answer) or 0, without a traceback,
without touching any file outside its output path, without opening any file outside the allowed
roots (a fixture tree of secrets checks it, with ``strace`` when it is installed), under 1 GiB of
memory and in under 30 s. :mod:`hostile.api_cases` holds the Python-API counterparts.
"""
