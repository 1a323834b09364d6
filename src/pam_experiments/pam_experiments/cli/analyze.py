"""analyze: Table 2, residual vibration and figures from experiment bags.

ros2 run pam_experiments analyze BAG [BAG ...] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pam_experiments.analysis import analyze_experiment, fault_lines, format_table


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('bags', nargs='+', help='bag folders written by the recorder or ros2 bag')
    ap.add_argument('--out', type=Path, default=None, help='folder for report.md, CSV and PNG')
    args = ap.parse_args(argv)
    try:
        results, rows, files = analyze_experiment(args.bags, args.out)
    except (ValueError, FileNotFoundError) as exc:
        print(f'analyze: {exc}', file=sys.stderr)
        return 2
    print(format_table(rows))
    for line in fault_lines(results):
        print(f'  {line}')
    for f in files:
        print(f'wrote {f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
