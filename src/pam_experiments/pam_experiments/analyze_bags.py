"""analyze: Table 2, residual vibration and figures from experiment bags.

ros2 run pam_experiments analyze BAG [BAG ...] [--out DIR]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pam_recording.bag import read_bag, typestore

from .analysis import format_table, runs_from_bag, summarize, write_report


def analyze(bags, out: Path | None, note: str = ''):
    store = typestore()
    results = []
    for bag in bags:
        data = read_bag(bag, store)
        runs = runs_from_bag(data)
        if not runs:
            raise ValueError(
                f'{bag}: no complete run (no run_start/run_end events on '
                '/pam/experiment/events) in the bag. analyze judges runs that a protocol '
                'runner marked: record with `ros2 run pam_recording recorder --ros-args -p '
                'bag:=DIR` while `ros2 run pam_experiments positioning` (or `make '
                'positioning`) runs the experiment; a bag of hand-sent targets has no runs '
                'to judge (tracking bags: `make tracking ARGS="--analyze BAG"`)'
            )
        results += runs
    rows = summarize(results)
    files = write_report(out, results, [Path(b) for b in bags], note) if out else []
    return results, rows, files


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('bags', nargs='+', help='bag folders written by the recorder or ros2 bag')
    ap.add_argument('--out', type=Path, default=None, help='folder for report.md, CSV and PNG')
    args = ap.parse_args(argv)
    try:
        _, rows, files = analyze(args.bags, args.out)
    except (ValueError, FileNotFoundError) as exc:
        print(f'analyze: {exc}', file=sys.stderr)
        return 2
    print(format_table(rows))
    for f in files:
        print(f'wrote {f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
