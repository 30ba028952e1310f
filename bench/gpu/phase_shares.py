#!/usr/bin/env python3
"""Prints the phases of a SCREE_CUDA_PHASE_TIMES file (lines "name seconds share", '#' comments)
as "name 51.2% name 46.8% ...", largest share first: the table column of bench/gpu/*.sh.

  phase_shares.py PHASE_FILE
"""
import sys


def main():
    phases = []
    with open(sys.argv[1]) as phase_file:
        for line in phase_file:
            if line.startswith("#") or not line.strip():
                continue
            name, _seconds, share = line.split()
            phases.append((float(share), name))
    phases.sort(reverse=True)
    print(" ".join(f"{name} {100 * share:.1f}%" for share, name in phases))


if __name__ == "__main__":
    main()
