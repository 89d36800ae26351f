#!/usr/bin/env python3
"""Read back a Wurster coater run (scripts/run_wurster.py): residence time in the spray zone per
primary particle, circulating mass flow up the tube, entity counts, time shares.

  wurster_post.py CASE_DIR [--tw0 T0 --tw1 T1]        prints one JSON line

What is measured and how: scripts/mcgtools/wurster.py.
"""
import sys

from mcgtools import wurster

if __name__ == "__main__":
    sys.exit(wurster.main())
